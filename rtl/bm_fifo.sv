// A synchronous FIFO of Depth entries of Width bits (any Depth >= 1, not only
// powers of two), with the bumpsim valid/ready handshake on both sides.
//
// Every output is a function of registers only, so no input reaches an output
// in the same cycle:
//   ready_o = count_o < Depth    (a push into a full FIFO waits, even when a pop
//                                 happens in the same cycle: ready_o must not
//                                 wait for ready_i)
//   valid_o = count_o > 0        (never depends on ready_i or valid_i)
//   data_o  = the head register  (not a read multiplexer behind a pointer)
// An entry pushed on cycle c is at the output from cycle c + 1 at the
// earliest; there is no fall-through path.
//
// The entries form a shift register with the head at entry 0: a pop moves
// every entry one place towards the head, and a push writes the first free
// entry after that move. This keeps data_o a plain register output for any
// Depth, at the cost of moving all entries on a pop; a pointer-based ring
// would read through a Depth-to-1 multiplexer instead.
//
// Handshake (valid/ready, as everywhere in bumpsim): a transfer happens on a
// clock edge with valid and ready both high; a raised valid, and its data,
// stay unchanged until that transfer. Entry data has no reset: count_q says
// which entries mean something.
module bm_fifo #(
  parameter int unsigned Width = 8,
  parameter int unsigned Depth = 2
) (
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  logic                       valid_i,
  output logic                       ready_o,
  input  logic [Width-1:0]           data_i,
  output logic                       valid_o,
  input  logic                       ready_i,
  output logic [Width-1:0]           data_o,
  output logic [$clog2(Depth+1)-1:0] count_o  // occupancy, 0 .. Depth entries
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam logic [CountWidth-1:0] FullCount = CountWidth'(Depth);

  logic [CountWidth-1:0] count_d, count_q, write_index;
  logic                  push, pop;
  assign ready_o = count_q != FullCount;
  assign valid_o = count_q != '0;
  assign push    = valid_i & ready_o;
  assign pop     = valid_o & ready_i;
  // The first free entry once this cycle's pop has moved the entries; below
  // Depth whenever push is high, because push needs count_q < Depth.
  assign write_index = pop ? count_q - 1'b1 : count_q;

  always_comb begin
    count_d = count_q;
    if (push && !pop) count_d = count_q + 1'b1;
    if (!push && pop) count_d = count_q - 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      count_q <= '0;
    end else begin
      count_q <= count_d;
    end
  end

  // Entry i is a register of its own in generate block g_entry[i]; entry i
  // takes shift_in[i], the entry behind it, on a pop. Separate registers
  // rather than one Depth * Width vector: Yosys 0.23 mis-sizes packed 2-D
  // arrays, and Verilator 5.006 emits C++ that does not compile when an
  // assertion samples a vector of 40 or more words (its sampled copy becomes
  // a loop whose counter is declared after use), which data_o would be as a
  // slice of such a vector.
  logic [Depth*Width-1:0] shift_in;
  assign shift_in[(Depth-1)*Width +: Width] = '0;  // behind the last entry

  for (genvar i = 0; i < Depth; i++) begin : g_entry
    logic [Width-1:0] data_d, data_q;
    always_comb begin
      data_d = data_q;
      if (pop) data_d = shift_in[i*Width +: Width];
      if (push && write_index == CountWidth'(i)) data_d = data_i;
    end
    always_ff @(posedge clk_i) begin
      data_q <= data_d;
    end
    if (i > 0) begin : g_behind
      assign shift_in[(i-1)*Width +: Width] = data_q;
    end
  end

  assign data_o  = g_entry[0].data_q;
  assign count_o = count_q;

`ifndef SYNTHESIS
  assert property (@(posedge clk_i) disable iff (!rst_ni) count_q <= FullCount)
    else $error("bm_fifo: more than Depth entries");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_o && !ready_i |=> valid_o && $stable(data_o))
    else $error("bm_fifo: output changed while stalled");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && !ready_o |=> valid_i && $stable(data_i))
    else $error("bm_fifo: input changed while stalled");
`endif

endmodule
