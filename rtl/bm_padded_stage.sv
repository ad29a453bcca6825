// A pipe stage around a fixed-latency unit whose own latency (UnitLatency)
// may be below the configured one (Latency, microarchitecture.<stage>.latency):
// the timing shell bm_credit_stage (TIMING.md section 3) with latency Latency,
// and a bm_delay_line of Latency - UnitLatency registers (none when they are
// equal) that pads the unit's result up to it. The unit sits beside the stage,
// as beside bm_credit_stage: it takes its input when issue_o is high, straight
// from the upstream's data, and hands its result to unit_valid_i and
// unit_data_i UnitLatency cycles later. It must take one item every Ii cycles
// and never stall inside (its ready_i tied high). The stage then has exactly
// the timing the TLM model evaluates for {Latency, Ii, Depth}.
//
// A configured latency below the unit's cannot be met: it stops elaboration.
module bm_padded_stage #(
  parameter int unsigned Width       = 8,
  parameter int unsigned Latency     = 1,  // L >= UnitLatency, the configured
  parameter int unsigned UnitLatency = 1,  // >= 0, the unit's own
  parameter int unsigned Ii          = 1,  // >= 1
  parameter int unsigned Depth       = 2   // D >= 1; D >= L + 1 for one item per cycle
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  output logic             ready_o,
  output logic             issue_o,       // the unit takes its input this cycle
  input  logic             unit_valid_i,  // the unit's result, UnitLatency cycles after issue_o
  input  logic [Width-1:0] unit_data_i,
  output logic             valid_o,
  input  logic             ready_i,
  output logic [Width-1:0] data_o
);

  localparam int unsigned Pad = Latency >= UnitLatency ? Latency - UnitLatency : 0;

  logic             done_valid;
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
    .issue_o     (issue_o),
    .done_valid_i(done_valid),
    .done_data_i (done_data),
    .valid_o     (valid_o),
    .ready_i     (ready_i),
    .data_o      (data_o)
  );

  bm_delay_line #(
    .Width  (Width),
    .Latency(Pad)
  ) u_pad (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(unit_valid_i),
    .data_i (unit_data_i),
    .valid_o(done_valid),
    .data_o (done_data)
  );

`ifndef SYNTHESIS
  initial begin
    if (Latency < UnitLatency) begin
      $fatal(1, "bm_padded_stage: the configured latency %0d is below the unit's %0d",
             Latency, UnitLatency);
    end
  end
`endif

endmodule
