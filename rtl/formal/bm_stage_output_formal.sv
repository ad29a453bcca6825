// Formal harness of bm_stage_output (scripts/formal). The tail is free: any
// cycle may bring a new item with any data, except that the stage's credits
// guarantee room for it, which is the one assumption: a tail item arrives
// only while the FIFO has a free entry (the items inside, the tail among
// them, are at most Depth). ready_i is free. One tracked item (track_i on its
// tail cycle) and the items ahead of it: the n-th pop is the n-th tail item,
// with its data (order, no loss, no duplication), and the FIFO never
// overflows.
//
// probe_entries (field i) is driven by the proof script from the FIFO's
// entry i (Yosys `connect` after `flatten`).
module bm_stage_output_formal #(
  parameter int unsigned Width = 4,
  parameter int unsigned Depth = 3
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic             tail_valid_i,
  input logic [Width-1:0] tail_data_i,
  input logic             ready_i,
  input logic             track_i
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam int unsigned GhostWidth = CountWidth + 2;

  logic                   valid_o;
  logic [Width-1:0]       data_o;
  logic [CountWidth-1:0]  count_o;
  logic [Depth*Width-1:0] probe_entries;

  bm_stage_output #(
    .Width(Width),
    .Depth(Depth)
  ) u_dut (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .tail_valid_i(tail_valid_i),
    .tail_data_i (tail_data_i),
    .valid_o     (valid_o),
    .ready_i     (ready_i),
    .data_o      (data_o),
    .count_o     (count_o)
  );

  logic pop;
  assign pop = valid_o & ready_i;

  initial assume (!rst_ni);

  logic [GhostWidth-1:0] items_d, items_q;  // in the FIFO (the tail is not counted)
  logic                  tracking_d, tracking_q;
  logic [GhostWidth-1:0] ahead_d, ahead_q;
  logic [Width-1:0]      tracked_d, tracked_q;
  logic                  out_stalled_q;
  logic [Width-1:0]      out_data_q;
  logic [GhostWidth-1:0] tracked_ahead;
  logic                  start, tracked_now, tracked_pop;
  // The tracked item on its tail cycle counts as tracked already: it may
  // leave at once.
  assign start         = tail_valid_i & track_i & ~tracking_q;
  assign tracked_now   = tracking_q | start;
  assign tracked_ahead = tracking_q ? ahead_q : items_q;
  assign tracked_pop   = tracked_now & pop & (tracked_ahead == '0);

  always_comb begin
    // every tail item enters the FIFO but the one that leaves at once
    items_d = items_q + GhostWidth'(tail_valid_i) - GhostWidth'(pop);
    tracking_d = tracked_now;
    ahead_d    = tracked_ahead;
    tracked_d  = start ? tail_data_i : tracked_q;
    if (tracked_now && pop) begin
      if (tracked_ahead == '0) tracking_d = 1'b0;
      else ahead_d = tracked_ahead - 1'b1;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      items_q       <= '0;
      tracking_q    <= 1'b0;
      ahead_q       <= '0;
      out_stalled_q <= 1'b0;
    end else begin
      items_q       <= items_d;
      tracking_q    <= tracking_d;
      ahead_q       <= ahead_d;
      out_stalled_q <= valid_o & ~ready_i;
    end
  end
  always_ff @(posedge clk_i) begin
    tracked_q  <= tracked_d;
    out_data_q <= data_o;
  end

  // The credit rule, from outside: a completed item finds room.
  always_comb begin
    if (rst_ni) assume (!tail_valid_i || items_q < GhostWidth'(Depth));
  end

  logic [Width-1:0] entry_at_ahead;
  always_comb begin
    entry_at_ahead = '0;
    for (int i = 0; i < Depth; i++) begin
      if (ahead_q == GhostWidth'(i)) entry_at_ahead = probe_entries[i*Width +: Width];
    end
  end

  always_comb begin
    if (rst_ni) begin
      a_count_ghost:   assert (GhostWidth'(count_o) == items_q);
      a_count_bound:   assert (items_q <= GhostWidth'(Depth));
      a_valid:         assert (valid_o == (items_q != '0 || tail_valid_i));
      a_tracked_out:   assert (!tracked_pop || data_o == tracked_d);
      a_tracked_in:    assert (!tracking_q || ahead_q < items_q);
      a_tracked_entry: assert (!tracking_q || entry_at_ahead == tracked_q);
      a_out_stable:    assert (!out_stalled_q || (valid_o && data_o == out_data_q));
    end
  end
  // Reachability (scripts/formal runs these as covers): the assumptions
  // leave the corners the properties are about reachable, so no proof above
  // holds only because the harness never gets there.
  always_comb begin
    if (rst_ni) begin
      c_fill:       cover (items_q == GhostWidth'(Depth - 1) && tail_valid_i && !ready_i);
      c_direct:     cover (start && tracked_pop);
      c_parked:     cover (tracking_q && tracked_pop && items_q == GhostWidth'(Depth));
    end
  end

endmodule
