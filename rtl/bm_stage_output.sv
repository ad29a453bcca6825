// The output side of a stage (TIMING.md section 3): the unit's last register,
// the tail, holds an item on the cycle it is done; the output comes from the
// FIFO's head when the FIFO holds anything, else from the tail. A tail item
// not taken on its first cycle moves into the FIFO at the end of it, and
// stays at the output unchanged. So an item can leave on the cycle it is
// done, and valid_o and data_o come from registers only (through one
// multiplexer for data_o), never from ready_i.
//
// The FIFO has Depth entries; the stage's credits must keep it from
// overflowing (an assertion checks it).
module bm_stage_output #(
  parameter int unsigned Width = 8,
  parameter int unsigned Depth = 2
) (
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  logic                       tail_valid_i,
  input  logic [Width-1:0]           tail_data_i,
  output logic                       valid_o,
  input  logic                       ready_i,
  output logic [Width-1:0]           data_o,
  output logic [$clog2(Depth+1)-1:0] count_o   // items in the FIFO
);

  // The tail parks unless it leaves directly: the FIFO is empty (so the tail
  // is the oldest item) and the downstream takes it.
  logic             park, fifo_ready, fifo_valid;
  logic [Width-1:0] fifo_data;
  assign park = tail_valid_i & (fifo_valid | ~ready_i);

  bm_fifo #(
    .Width(Width),
    .Depth(Depth)
  ) u_fifo (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(park),
    .ready_o(fifo_ready),
    .data_i (tail_data_i),
    .valid_o(fifo_valid),
    .ready_i(ready_i),
    .data_o (fifo_data),
    .count_o(count_o)
  );

  assign valid_o = fifo_valid | tail_valid_i;
  assign data_o  = fifo_valid ? fifo_data : tail_data_i;

`ifndef SYNTHESIS
  // The credit rule's point: a completed item always finds room.
  assert property (@(posedge clk_i) disable iff (!rst_ni) park |-> fifo_ready)
    else $error("bm_stage_output: output FIFO overflow");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_o && !ready_i |=> valid_o && $stable(data_o))
    else $error("bm_stage_output: output changed while stalled");
`endif

endmodule
