// The timing shell of one fixed-latency stage with an output FIFO and credit
// flow control (TIMING.md section 3): latency L, initiation interval Ii,
// output FIFO depth Depth (D). The unit that computes sits beside the shell:
// the shell says when the unit takes its input (issue_o, the accept) and
// receives the unit's result L cycles later (done_valid_i, done_data_i). The
// unit must take one item every Ii cycles and never stall inside; a pipeline
// with its ready_i tied high does (every bumpsim unit is one), and so does
// bm_delay_line (bm_delay_stage is the shell around one).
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
// Structure. bm_credits counts the credits; the unit's last register (the
// tail) holds the item on cycle a + L, and bm_stage_output takes it from
// there: the output comes from the FIFO's head when the FIFO holds anything,
// else from the tail; a tail item not taken on its first cycle moves into the
// FIFO at the end of it, and stays at the output unchanged. The FIFO has D
// entries. Credits bound the items accepted and not popped to D, and every
// item in the unit or the FIFO is one of them, so the FIFO never overflows
// and the unit never stops: it is never back-pressured. valid_o, data_o and
// ready_o come from registers only (through one multiplexer for data_o),
// never from valid_i or ready_i.
//
// Reset drops every item in flight and every credit.
module bm_credit_stage #(
  parameter int unsigned Width   = 8,
  parameter int unsigned Latency = 1,  // L >= 1, the unit's; checked by the assertions
  parameter int unsigned Ii      = 1,  // >= 1
  parameter int unsigned Depth   = 2   // D >= 1; D >= L + 1 for one item per cycle
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  output logic             ready_o,
  output logic             issue_o,       // the unit takes its input this cycle
  input  logic             done_valid_i,  // the unit's result, L cycles after issue_o
  input  logic [Width-1:0] done_data_i,
  output logic             valid_o,
  input  logic             ready_i,
  output logic [Width-1:0] data_o
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);

  logic accept, pop;
  assign accept  = valid_i & ready_o;
  assign pop     = valid_o & ready_i;
  assign issue_o = accept;

  // ---------------------------------------------------------------- credits
  logic                  credit_free, interval_free;
  logic [CountWidth-1:0] in_flight;
  assign ready_o = credit_free & interval_free;

  bm_credits #(
    .Depth(Depth)
  ) u_credits (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .accept_i(accept),
    .pop_i   (pop),
    .free_o  (credit_free),
    .count_o (in_flight)
  );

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

  // ---------------------------------------------------------------- output
  logic [CountWidth-1:0] fifo_count;

  bm_stage_output #(
    .Width(Width),
    .Depth(Depth)
  ) u_output (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .tail_valid_i(done_valid_i),
    .tail_data_i (done_data_i),
    .valid_o     (valid_o),
    .ready_i     (ready_i),
    .data_o      (data_o),
    .count_o     (fifo_count)
  );

`ifndef SYNTHESIS
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && !ready_o |=> valid_i)
    else $error("bm_credit_stage: valid_i dropped while stalled");
  // The unit delivers every item exactly L cycles after its issue.
  logic [Latency-1:0] issued_d, issued_q;
  if (Latency == 1) begin : g_issued_one
    assign issued_d = accept;
  end else begin : g_issued_shift
    assign issued_d = {issued_q[Latency-2:0], accept};
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      issued_q <= '0;
    end else begin
      issued_q <= issued_d;
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni) done_valid_i == issued_q[Latency-1])
    else $error("bm_credit_stage: the unit's result is not L cycles after its issue");
  // Every credit in use is an item in the unit or in the FIFO: none is lost
  // or made up inside.
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      32'(in_flight) == $countones(issued_q) + 32'(fifo_count))
    else $error("bm_credit_stage: credits do not match the items inside");
`endif

endmodule
