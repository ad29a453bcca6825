// Formal harness of bm_fifo (scripts/formal). Free inputs, constrained to the
// handshake rule by assumptions; a ghost count of the items pushed and not
// popped; one tracked item, chosen by the free input track_i at its push, and
// the number of items ahead of it. The tracked item may be any item, so the
// properties below say that the n-th pop returns the n-th push's data for
// every n: order preserved, nothing lost, nothing duplicated.
//
// probe_entries is driven by the proof script (Yosys `connect` after
// `flatten`) from the FIFO's entry registers g_entry[i].data_q, field i; the
// invariants on it make the proof inductive.
module bm_fifo_formal #(
  parameter int unsigned Width = 4,
  parameter int unsigned Depth = 3,
  // 0: the interface properties only, without the invariants on the entry
  // registers; induction cannot close then (see a_tracked_entry)
  parameter bit          Strengthen = 1'b1
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic             valid_i,
  input logic [Width-1:0] data_i,
  input logic             ready_i,
  input logic             track_i
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam int unsigned GhostWidth = CountWidth + 2;  // wide enough to show an overflow

  logic                  ready_o, valid_o;
  logic [Width-1:0]      data_o;
  logic [CountWidth-1:0] count_o;
  logic [Depth*Width-1:0] probe_entries;

  bm_fifo #(
    .Width(Width),
    .Depth(Depth)
  ) u_dut (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(valid_i),
    .ready_o(ready_o),
    .data_i (data_i),
    .valid_o(valid_o),
    .ready_i(ready_i),
    .data_o (data_o),
    .count_o(count_o)
  );

  logic push, pop;
  assign push = valid_i & ready_o;
  assign pop  = valid_o & ready_i;

  // ---------------------------------------------------------------- protocol
  // Reset on the first cycle; later resets may come at any time.
  initial assume (!rst_ni);

  // The upstream holds a stalled valid and its data.
  logic             in_stalled_q, out_stalled_q;
  logic [Width-1:0] in_data_q, out_data_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_stalled_q  <= 1'b0;
      out_stalled_q <= 1'b0;
    end else begin
      in_stalled_q  <= valid_i & ~ready_o;
      out_stalled_q <= valid_o & ~ready_i;
    end
  end
  always_ff @(posedge clk_i) begin
    in_data_q  <= data_i;
    out_data_q <= data_o;
  end
  always_comb begin
    if (rst_ni && in_stalled_q) assume (valid_i && data_i == in_data_q);
  end

  // ---------------------------------------------------------------- ghosts
  logic [GhostWidth-1:0] items_d, items_q;  // pushed, not popped
  logic                  tracking_d, tracking_q;
  logic [GhostWidth-1:0] ahead_d, ahead_q;  // items ahead of the tracked one
  logic [Width-1:0]      tracked_d, tracked_q;
  logic                  start, tracked_pop;
  assign start       = push & track_i & ~tracking_q;
  assign tracked_pop = tracking_q & pop & (ahead_q == '0);

  always_comb begin
    items_d = items_q + GhostWidth'(push) - GhostWidth'(pop);
    tracking_d = tracking_q;
    ahead_d    = ahead_q;
    tracked_d  = tracked_q;
    if (tracking_q && pop) begin
      if (ahead_q == '0) tracking_d = 1'b0;
      else ahead_d = ahead_q - 1'b1;
    end
    if (start) begin
      tracking_d = 1'b1;
      ahead_d    = items_q - GhostWidth'(pop);
      tracked_d  = data_i;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      items_q    <= '0;
      tracking_q <= 1'b0;
      ahead_q    <= '0;
    end else begin
      items_q    <= items_d;
      tracking_q <= tracking_d;
      ahead_q    <= ahead_d;
    end
  end
  always_ff @(posedge clk_i) begin
    tracked_q <= tracked_d;
  end

  // ---------------------------------------------------------------- properties
  logic [Width-1:0] entry_at_ahead;
  always_comb begin
    entry_at_ahead = '0;
    for (int i = 0; i < Depth; i++) begin
      if (ahead_q == GhostWidth'(i)) entry_at_ahead = probe_entries[i*Width +: Width];
    end
  end

  always_comb begin
    if (rst_ni) begin
      // no overflow, no underflow: the occupancy is the items pushed and not
      // popped, and never more than Depth
      a_count_ghost: assert (GhostWidth'(count_o) == items_q);
      a_count_bound: assert (items_q <= GhostWidth'(Depth));
      // the flags are the occupancy's, so from registers only
      a_ready_full:  assert (ready_o == (items_q != GhostWidth'(Depth)));
      a_valid_empty: assert (valid_o == (items_q != '0));
      // order, loss, duplication: the tracked item is inside, at its place,
      // and leaves with its data when every item ahead of it has left
      a_tracked_in:    assert (!tracking_q || ahead_q < items_q);
      a_tracked_out:   assert (!tracked_pop || data_o == tracked_q);
      // the entry registers: the tracked item sits at its place, and the
      // head register is the output (no read multiplexer). Without these an
      // unreachable state with a wrong entry behind the head satisfies every
      // other property for as many cycles as pops are withheld, so no k
      // closes the induction.
      if (Strengthen) begin
        a_tracked_entry: assert (!tracking_q || entry_at_ahead == tracked_q);
        a_head:          assert (data_o == probe_entries[0 +: Width]);
      end
      // the downstream sees a stalled item unchanged
      a_out_stable:    assert (!out_stalled_q || (valid_o && data_o == out_data_q));
    end
  end
  // Reachability (scripts/formal runs these as covers): the assumptions
  // leave the corners the properties are about reachable, so no proof above
  // holds only because the harness never gets there.
  always_comb begin
    if (rst_ni) begin
      c_full_stall: cover (items_q == GhostWidth'(Depth) && valid_i && !ready_o);
      c_tracked_full: cover (tracked_pop && items_q == GhostWidth'(Depth));
      // (a push beside a pop needs a second entry)
      if (Depth > 1) c_push_pop: cover (push && pop && tracking_q && ahead_q != '0);
    end
  end

endmodule
