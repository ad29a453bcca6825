// Simulation-only checks of a fixed-latency stream unit (the handshake rule of
// rtl/README.md): on both sides, a raised valid and its data stay unchanged
// until the transfer; and one register per stage means never more than Limit
// items in flight, which also catches an item duplicated inside. A unit
// instantiates it under `ifndef SYNTHESIS with its ports concatenated into
// in_data_i and out_data_i; Unit and Items name the unit and its items in the
// messages.
module bm_stream_checker #(
  parameter int unsigned InWidth  = 1,
  parameter int unsigned OutWidth = 1,
  parameter int unsigned Limit    = 1,
  parameter              Unit     = "unit",
  parameter              Items    = "items"
) (
  input logic                clk_i,
  input logic                rst_ni,
  input logic                in_valid_i,
  input logic                in_ready_i,
  input logic [InWidth-1:0]  in_data_i,
  input logic                out_valid_i,
  input logic                out_ready_i,
  input logic [OutWidth-1:0] out_data_i
);

`ifndef SYNTHESIS
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_i && !out_ready_i |=> out_valid_i && $stable(out_data_i))
    else $error("%s: output changed while stalled", Unit);
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      in_valid_i && !in_ready_i |=> in_valid_i && $stable(in_data_i))
    else $error("%s: input changed while stalled", Unit);

  int unsigned in_flight_d, in_flight_q;
  always_comb begin
    in_flight_d = in_flight_q;
    if (in_valid_i && in_ready_i) in_flight_d = in_flight_d + 1;
    if (out_valid_i && out_ready_i) in_flight_d = in_flight_d - 1;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_flight_q <= 0;
    end else begin
      in_flight_q <= in_flight_d;
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni) in_flight_q <= Limit)
    else $error("%s: more than %0d %s in flight", Unit, Limit, Items);
`endif

endmodule
