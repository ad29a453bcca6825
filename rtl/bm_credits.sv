// The credit counter of TIMING.md section 3: the items accepted and not yet
// popped, as of the start of the cycle, and whether a credit is free for an
// accept this cycle (fewer than Depth in use). An accept and a pop in the same
// cycle cancel; a pop's credit is usable from the next cycle, so free_o is a
// function of registers only and never waits for the downstream's ready.
module bm_credits #(
  parameter int unsigned Depth = 2
) (
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  logic                       accept_i,
  input  logic                       pop_i,
  output logic                       free_o,
  output logic [$clog2(Depth+1)-1:0] count_o
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam logic [CountWidth-1:0] DepthCount = CountWidth'(Depth);

  logic [CountWidth-1:0] in_flight_d, in_flight_q;
  assign free_o  = in_flight_q < DepthCount;
  assign count_o = in_flight_q;

  always_comb begin
    in_flight_d = in_flight_q;
    if (accept_i && !pop_i) in_flight_d = in_flight_q + 1'b1;
    if (!accept_i && pop_i) in_flight_d = in_flight_q - 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_flight_q <= '0;
    end else begin
      in_flight_q <= in_flight_d;
    end
  end

`ifndef SYNTHESIS
  assert property (@(posedge clk_i) disable iff (!rst_ni) accept_i |-> free_o)
    else $error("bm_credits: an accept without a free credit");
  assert property (@(posedge clk_i) disable iff (!rst_ni) in_flight_q <= DepthCount)
    else $error("bm_credits: more than Depth credits in use");
  assert property (@(posedge clk_i) disable iff (!rst_ni) pop_i |-> in_flight_q != '0 || accept_i)
    else $error("bm_credits: a pop with no item in flight");
`endif

endmodule
