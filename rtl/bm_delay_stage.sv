// A stage whose unit is a plain delay of Latency cycles: the timing shell
// bm_credit_stage around bm_delay_line. It carries data_i unchanged to data_o
// with the stage timing of TIMING.md section 3, which makes it the timing
// reference of every stage (tests/rtl_timing checks it cycle by cycle against
// the TLM's recurrence) and a pipeline register stage with credits where a
// design needs one.
module bm_delay_stage #(
  parameter int unsigned Width   = 8,
  parameter int unsigned Latency = 1,  // L >= 1
  parameter int unsigned Ii      = 1,  // >= 1
  parameter int unsigned Depth   = 2   // D >= 1; D >= L + 1 for one item per cycle
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  output logic             ready_o,
  input  logic [Width-1:0] data_i,
  output logic             valid_o,
  input  logic             ready_i,
  output logic [Width-1:0] data_o
);

  logic             issue, done_valid;
  logic [Width-1:0] done_data;

  bm_credit_stage #(
    .Width  (Width),
    .Latency(Latency),
    .Ii     (Ii),
    .Depth  (Depth)
  ) u_shell (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .valid_i     (valid_i),
    .ready_o     (ready_o),
    .issue_o     (issue),
    .done_valid_i(done_valid),
    .done_data_i (done_data),
    .valid_o     (valid_o),
    .ready_i     (ready_i),
    .data_o      (data_o)
  );

  bm_delay_line #(
    .Width  (Width),
    .Latency(Latency)
  ) u_line (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(issue),
    .data_i (data_i),
    .valid_o(done_valid),
    .data_o (done_data)
  );

`ifndef SYNTHESIS
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && !ready_o |=> valid_i && $stable(data_i))
    else $error("bm_delay_stage: input changed while stalled");
`endif

endmodule
