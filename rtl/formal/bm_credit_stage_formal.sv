// Formal harness of bm_credit_stage (scripts/formal). The unit beside the
// shell is a delay line of Latency registers here (as bm_delay_stage has),
// which takes data_i on issue_o; the upstream holds a stalled valid and its
// data; ready_i is free. Ghosts: the items accepted and not popped, the
// cycles since the last accept, and one tracked item (track_i at its accept)
// with the items ahead of it and its age, so the properties hold for every
// item: the n-th pop is the n-th accept, with its data, no earlier than L
// cycles after it (order, no loss, no duplication, TIMING.md section 3).
//
// probe_* are driven by the proof script (Yosys `connect` after `flatten`):
// probe_in_flight from u_credits.in_flight_q, probe_fifo_count from the
// output FIFO's count_q, probe_entries (field i) from its entry i,
// probe_wait from g_interval.wait_q when Ii > 1.
module bm_credit_stage_formal #(
  parameter int unsigned Width   = 3,
  parameter int unsigned Latency = 2,
  parameter int unsigned Ii      = 1,
  parameter int unsigned Depth   = 3
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic             valid_i,
  input logic [Width-1:0] data_i,
  input logic             ready_i,
  input logic             track_i
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam int unsigned GhostWidth = CountWidth + 2;
  localparam int unsigned AgeWidth   = $clog2(Latency + 2);
  localparam int unsigned SinceWidth = $clog2(Ii + 1);
  localparam int unsigned WaitWidth  = Ii > 1 ? $clog2(Ii) : 1;

  logic                   ready_o, issue_o, valid_o;
  logic [Width-1:0]       data_o;
  logic                   done_valid;
  logic [Width-1:0]       done_data;
  logic [CountWidth-1:0]  probe_in_flight, probe_fifo_count;
  logic [Depth*Width-1:0] probe_entries;
  logic [WaitWidth-1:0]   probe_wait;

  bm_credit_stage #(
    .Width  (Width),
    .Latency(Latency),
    .Ii     (Ii),
    .Depth  (Depth)
  ) u_dut (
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

  // ---------------------------------------------------------------- the unit
  // Stage j holds the item issued j + 1 cycles ago; the last stage is the tail.
  logic [Latency-1:0]       unit_valid_d, unit_valid_q;
  logic [Latency*Width-1:0] unit_data_d, unit_data_q;
  if (Latency == 1) begin : g_unit_one
    assign unit_valid_d = issue_o;
    assign unit_data_d  = data_i;
  end else begin : g_unit_shift
    assign unit_valid_d = {unit_valid_q[Latency-2:0], issue_o};
    assign unit_data_d  = {unit_data_q[(Latency-1)*Width-1:0], data_i};
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      unit_valid_q <= '0;
    end else begin
      unit_valid_q <= unit_valid_d;
    end
  end
  always_ff @(posedge clk_i) begin
    unit_data_q <= unit_data_d;
  end
  assign done_valid = unit_valid_q[Latency-1];
  assign done_data  = unit_data_q[(Latency-1)*Width +: Width];

  logic accept, pop;
  assign accept = valid_i & ready_o;
  assign pop    = valid_o & ready_i;

  // ---------------------------------------------------------------- protocol
  initial assume (!rst_ni);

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
  logic [GhostWidth-1:0] items_d, items_q;
  logic [SinceWidth-1:0] since_d, since_q;  // cycles since the last accept, saturated at Ii
  logic                  tracking_d, tracking_q;
  logic [GhostWidth-1:0] ahead_d, ahead_q;
  logic [AgeWidth-1:0]   age_d, age_q;      // cycles since its accept, saturated at L + 1
  logic [Width-1:0]      tracked_d, tracked_q;
  logic                  start, tracked_pop;
  assign start       = accept & track_i & ~tracking_q;
  assign tracked_pop = tracking_q & pop & (ahead_q == '0);

  always_comb begin
    items_d    = items_q + GhostWidth'(accept) - GhostWidth'(pop);
    since_d    = since_q;
    if (accept) since_d = SinceWidth'(1);
    else if (since_q < SinceWidth'(Ii)) since_d = since_q + 1'b1;
    tracking_d = tracking_q;
    ahead_d    = ahead_q;
    age_d      = age_q;
    tracked_d  = tracked_q;
    if (tracking_q) begin
      if (age_q < AgeWidth'(Latency + 1)) age_d = age_q + 1'b1;
      if (pop) begin
        if (ahead_q == '0) tracking_d = 1'b0;
        else ahead_d = ahead_q - 1'b1;
      end
    end
    if (start) begin
      tracking_d = 1'b1;
      ahead_d    = items_q - GhostWidth'(pop);
      age_d      = AgeWidth'(1);
      tracked_d  = data_i;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      items_q    <= '0;
      since_q    <= SinceWidth'(Ii);
      tracking_q <= 1'b0;
      ahead_q    <= '0;
      age_q      <= '0;
    end else begin
      items_q    <= items_d;
      since_q    <= since_d;
      tracking_q <= tracking_d;
      ahead_q    <= ahead_d;
      age_q      <= age_d;
    end
  end
  always_ff @(posedge clk_i) begin
    tracked_q <= tracked_d;
  end

  // ---------------------------------------------------------------- properties
  logic [GhostWidth-1:0] unit_items, unit_older;  // items in the unit; those older than the tracked
  logic [Width-1:0]      entry_at_ahead, unit_at_age;
  logic                  unit_valid_at_age;
  logic                  in_unit, in_fifo;
  assign in_unit = tracking_q && age_q <= AgeWidth'(Latency);
  assign in_fifo = tracking_q && age_q > AgeWidth'(Latency);
  always_comb begin
    unit_items        = '0;
    unit_older        = '0;
    unit_at_age       = '0;
    unit_valid_at_age = 1'b0;
    entry_at_ahead    = '0;
    for (int j = 0; j < Latency; j++) begin
      unit_items = unit_items + GhostWidth'(unit_valid_q[j]);
      if (AgeWidth'(j + 1) > age_q) unit_older = unit_older + GhostWidth'(unit_valid_q[j]);
      if (AgeWidth'(j + 1) == age_q) begin
        unit_at_age       = unit_data_q[j*Width +: Width];
        unit_valid_at_age = unit_valid_q[j];
      end
    end
    for (int i = 0; i < Depth; i++) begin
      if (ahead_q == GhostWidth'(i)) entry_at_ahead = probe_entries[i*Width +: Width];
    end
  end

  logic park;
  assign park = done_valid & (probe_fifo_count != '0 | ~ready_i);

  always_comb begin
    if (rst_ni) begin
      // the credit invariant: the credits in use are the items accepted and
      // not popped, exactly the items in the unit and in the FIFO, at most D
      // (free credits + items in flight = D)
      a_credits_ghost: assert (GhostWidth'(probe_in_flight) == items_q);
      a_credits_inside: assert (items_q == unit_items + GhostWidth'(probe_fifo_count));
      a_credits_bound: assert (items_q <= GhostWidth'(Depth));
      // the output FIFO never overflows: a parking tail always finds room
      a_no_overflow:   assert (!park || probe_fifo_count != CountWidth'(Depth));
      // ready_o is TIMING.md's: a credit free and the interval passed; both
      // are registers' (no input reaches ready_o)
      a_ready:         assert (ready_o == (items_q < GhostWidth'(Depth) &&
                                           since_q >= SinceWidth'(Ii)));
      a_empty:         assert (items_q != '0 || !valid_o);
      // the oldest item is at the output exactly from L cycles after its
      // accept, and leaves with its data
      a_oldest_valid:  assert (!(tracking_q && ahead_q == '0) ||
                               valid_o == (age_q >= AgeWidth'(Latency)));
      a_tracked_out:   assert (!tracked_pop || data_o == tracked_q);
      a_tracked_in:    assert (!tracking_q || ahead_q < items_q);
      // where the tracked item is: in the unit at its age, or in the FIFO
      // behind the items ahead of it (the invariants that make it inductive)
      a_track_unit:    assert (!in_unit || (unit_valid_at_age && unit_at_age == tracked_q &&
                                            ahead_q == GhostWidth'(probe_fifo_count) +
                                                       unit_older));
      a_track_fifo:    assert (!in_fifo || (ahead_q < GhostWidth'(probe_fifo_count) &&
                                            entry_at_ahead == tracked_q));
      a_out_stable:    assert (!out_stalled_q || (valid_o && data_o == out_data_q));
    end
  end

  if (Ii > 1) begin : g_interval
    always_comb begin
      if (rst_ni) begin
        a_wait: assert (32'(probe_wait) == (since_q >= SinceWidth'(Ii) ? 0 : Ii - 32'(since_q)));
      end
    end
  end else begin : g_every_cycle
    logic unused_probe_wait;
    assign unused_probe_wait = ^probe_wait;
  end
  // Reachability (scripts/formal runs these as covers): the assumptions
  // leave the corners the properties are about reachable, so no proof above
  // holds only because the harness never gets there.
  always_comb begin
    if (rst_ni) begin
      c_full:       cover (items_q == GhostWidth'(Depth) && valid_i && !ready_o);
      c_fifo_full:  cover (probe_fifo_count == CountWidth'(Depth - 1) && park);
      c_waited:     cover (tracked_pop && age_q > AgeWidth'(Latency));
      c_direct:     cover (tracked_pop && age_q == AgeWidth'(Latency) && ahead_q == '0);
    end
  end

endmodule
