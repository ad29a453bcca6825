// A counter with enable: the smallest design that shows clock, asynchronous
// reset and state crossing the Verilator/SystemC boundary.
module bm_smoke_counter (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       en_i,
  output logic [7:0] count_o
);
  logic [7:0] count_d, count_q;

  always_comb begin
    count_d = count_q;
    if (en_i) count_d = count_q + 8'd1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) count_q <= 8'd0;
    else         count_q <= count_d;
  end

  assign count_o = count_q;
endmodule
