// The timing shell of one fixed-latency stage with an output FIFO and credit
// flow control (TIMING.md section 3): Latency L, initiation interval Ii, output
// FIFO depth Depth (D). The shell carries data_i unchanged through an L-cycle
// delay line, the place where a real unit computes, so it can later wrap any
// unit that takes one item every Ii cycles and never stalls inside.
//
// Cycles. "Item k is accepted on cycle a[k]" means valid_i and ready_o are
// both high during cycle a[k], so the transfer happens at the clock edge that
// ends it; "popped on cycle p[k]" likewise for valid_o and ready_i. Then:
//   a[k] = max(in[k], a[k-1] + Ii, p[k-D] + 1)
//     in[k]: the first cycle with valid_i high for item k; absent terms
//     (k < 1, k < D) drop out. ready_o is high on cycle c exactly when
//     c >= a[k-1] + Ii and fewer than D items accepted before c are still
//     not popped before c: a pop on cycle p frees its credit from p + 1,
//     so ready_o never waits for ready_i.
//   valid_o is high on cycle c exactly when the oldest item not yet popped,
//     h, has a[h] + L <= c; so p[k] >= a[k] + L, with equality when the
//     downstream is ready, and the downstream's accept is p[k] (TIMING.md:
//     p[s][k] = a[s+1][k]). With an always-ready downstream, one item per
//     Ii cycles, and D >= L + 1, items leave L cycles after they enter.
//
// Structure. The delay line has L registers, the last of which (the tail)
// holds the item on cycle a + L, as a unit with L register stages and a
// registered output would. The output comes from the FIFO's head when the
// FIFO holds anything, else from the tail; a tail item not taken on its
// first cycle moves into the FIFO at the end of it, and stays at the output
// unchanged. The FIFO has D entries. Credits bound the items accepted and not
// popped to D, and every item in the delay line or the FIFO is one of them,
// so the FIFO never overflows and the delay line never stops: the unit inside
// is never back-pressured. valid_o, data_o and ready_o come from registers
// only (through one multiplexer for data_o), never from valid_i or ready_i.
//
// Delay-line data registers and FIFO entries have no reset: the valid bits
// and the FIFO count say which hold items. Reset drops every item in flight
// and every credit.
module bm_credit_stage #(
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

  localparam int unsigned CountWidth = $clog2(Depth + 1);  // 0 .. Depth
  localparam logic [CountWidth-1:0] DepthCount = CountWidth'(Depth);

  logic accept, pop;
  assign accept = valid_i & ready_o;
  assign pop    = valid_o & ready_i;

  // ---------------------------------------------------------------- credits
  // Items accepted and not yet popped, as of the start of this cycle.
  logic [CountWidth-1:0] in_flight_d, in_flight_q;
  logic                  credit_free, interval_free;
  assign credit_free = in_flight_q < DepthCount;
  assign ready_o     = credit_free & interval_free;

  always_comb begin
    in_flight_d = in_flight_q;
    if (accept && !pop) in_flight_d = in_flight_q + 1'b1;
    if (!accept && pop) in_flight_d = in_flight_q - 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_flight_q <= '0;
    end else begin
      in_flight_q <= in_flight_d;
    end
  end

  // ---------------------------------------------------------------- interval
  if (Ii > 1) begin : g_interval
    // Cycles still to wait after an accept: Ii - 1 down to 0.
    localparam int unsigned WaitWidth = $clog2(Ii);
    logic [WaitWidth-1:0] wait_d, wait_q;
    always_comb begin
      wait_d = wait_q;
      if (accept) begin
        wait_d = WaitWidth'(Ii - 1);
      end else if (wait_q != '0) begin
        wait_d = wait_q - 1'b1;
      end
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        wait_q <= '0;
      end else begin
        wait_q <= wait_d;
      end
    end
    assign interval_free = wait_q == '0;
  end else begin : g_every_cycle
    assign interval_free = 1'b1;
  end

  // ---------------------------------------------------------------- delay line
  // Register i (generate block g_line[i]) holds the item accepted i + 1
  // cycles ago; the line shifts every cycle. One register per block, as in
  // bm_fifo and for the same reasons (Yosys and packed 2-D arrays, Verilator
  // and assertions on wide vectors).
  logic [Latency-1:0] line_valid;  // the valid bits, for the assertions

  for (genvar i = 0; i < Latency; i++) begin : g_line
    logic             valid_d, valid_q;
    logic [Width-1:0] data_d, data_q;
    if (i == 0) begin : g_from_input
      assign valid_d = accept;
      assign data_d  = data_i;
    end else begin : g_from_line
      assign valid_d = g_line[i-1].valid_q;
      assign data_d  = g_line[i-1].data_q;
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q <= 1'b0;
      end else begin
        valid_q <= valid_d;
      end
    end
    always_ff @(posedge clk_i) begin
      data_q <= data_d;
    end
    assign line_valid[i] = valid_q;
  end

  logic             tail_valid;
  logic [Width-1:0] tail_data;
  assign tail_valid = g_line[Latency-1].valid_q;
  assign tail_data  = g_line[Latency-1].data_q;

  // ---------------------------------------------------------------- output FIFO
  // The tail item parks in the FIFO unless it leaves directly: the FIFO is
  // empty (so the tail is the oldest item) and the downstream takes it.
  logic                  park, fifo_ready, fifo_valid;
  logic [Width-1:0]      fifo_data;
  logic [CountWidth-1:0] fifo_count;
  assign park = tail_valid & (fifo_valid | ~ready_i);

  bm_fifo #(
    .Width(Width),
    .Depth(Depth)
  ) u_fifo (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(park),
    .ready_o(fifo_ready),
    .data_i (tail_data),
    .valid_o(fifo_valid),
    .ready_i(ready_i),
    .data_o (fifo_data),
    .count_o(fifo_count)
  );

  assign valid_o = fifo_valid | tail_valid;
  assign data_o  = fifo_valid ? fifo_data : tail_data;

`ifndef SYNTHESIS
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_o && !ready_i |=> valid_o && $stable(data_o))
    else $error("bm_credit_stage: output changed while stalled");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && !ready_o |=> valid_i && $stable(data_i))
    else $error("bm_credit_stage: input changed while stalled");
  assert property (@(posedge clk_i) disable iff (!rst_ni) in_flight_q <= DepthCount)
    else $error("bm_credit_stage: more than Depth credits in use");
  // The credit rule's point: a completed item always finds room.
  assert property (@(posedge clk_i) disable iff (!rst_ni) park |-> fifo_ready)
    else $error("bm_credit_stage: output FIFO overflow");
  // Every credit in use is an item in the delay line or in the FIFO: none is
  // lost or made up inside.
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      32'(in_flight_q) == $countones(line_valid) + 32'(fifo_count))
    else $error("bm_credit_stage: credits do not match the items inside");
`endif

endmodule
