// Formal harness of bm_a2_fetch's request/response bookkeeping
// (scripts/formal). Free inputs: the fragments (held while stalled), the
// memory's request ready, its responses (in order, one per cycle, each for a
// request already taken or taken in the same cycle, with any data), the
// texture width (constant between resets) and A3's ready. Ghosts: the
// fragments accepted and not popped (the credits), the requests without a
// response, and one tracked fragment (track_i at its accept): the responses
// ahead of its own, the fragments ahead of it, its own response word and the
// phase it is in (waiting for the response, at the tail, in the output
// FIFO). So for every fragment: it leaves with its own user bits and the
// decode of its own response, in order, once (TIMING.md section 4).
//
// probe_* are driven by the proof script (Yosys `connect` after `flatten`):
// the credit count, the response register and its valid bit, the count and
// entries of the waiting FIFO (u_waiting) and of the output FIFO
// (u_output.u_fifo).
module bm_a2_fetch_formal #(
  parameter int unsigned CoordBits      = 2,
  parameter int unsigned AddrBits       = 6,
  parameter int unsigned TexelBytes     = 1,
  parameter int unsigned TexelThetaBits = 3,
  parameter int unsigned TexelPhiBits   = 4,
  parameter int unsigned AngleBits      = 6,
  parameter int unsigned Depth          = 3,
  parameter int unsigned UserWidth      = 2
) (
  input logic                    clk_i,
  input logic                    rst_ni,
  input logic                    valid_i,
  input logic [CoordBits-1:0]    texel_i_i,
  input logic [CoordBits-1:0]    texel_j_i,
  input logic [UserWidth-1:0]    user_i,
  input logic [CoordBits-1:0]    tex_width_i,
  input logic                    req_ready_i,
  input logic                    resp_valid_i,
  input logic [8*TexelBytes-1:0] resp_data_i,
  input logic                    ready_i,
  input logic                    track_i
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam int unsigned GhostWidth = CountWidth + 2;
  localparam int unsigned WordBits   = 8 * TexelBytes;
  localparam int unsigned OutWidth   = 2 * AngleBits + UserWidth;
  localparam int unsigned InWidth    = 2 * CoordBits + UserWidth;

  logic                  ready_o, req_valid_o, resp_ready_o, valid_o;
  logic [AddrBits-1:0]   req_addr_o;
  logic [AngleBits-1:0]  normal_theta_o, normal_phi_o;
  logic [UserWidth-1:0]  user_o;

  logic [CountWidth-1:0]     probe_in_flight, probe_waiting_count, probe_out_count;
  logic                      probe_response_valid;
  logic [WordBits-1:0]       probe_response_word;
  logic [Depth*UserWidth-1:0] probe_waiting;
  logic [Depth*OutWidth-1:0]  probe_out;

  bm_a2_fetch #(
    .CoordBits     (CoordBits),
    .AddrBits      (AddrBits),
    .TexelBytes    (TexelBytes),
    .TexelThetaBits(TexelThetaBits),
    .TexelPhiBits  (TexelPhiBits),
    .AngleBits     (AngleBits),
    .Depth         (Depth),
    .UserWidth     (UserWidth)
  ) u_dut (
    .clk_i         (clk_i),
    .rst_ni        (rst_ni),
    .valid_i       (valid_i),
    .ready_o       (ready_o),
    .texel_i_i     (texel_i_i),
    .texel_j_i     (texel_j_i),
    .user_i        (user_i),
    .tex_width_i   (tex_width_i),
    .req_valid_o   (req_valid_o),
    .req_ready_i   (req_ready_i),
    .req_addr_o    (req_addr_o),
    .resp_valid_i  (resp_valid_i),
    .resp_ready_o  (resp_ready_o),
    .resp_data_i   (resp_data_i),
    .valid_o       (valid_o),
    .ready_i       (ready_i),
    .normal_theta_o(normal_theta_o),
    .normal_phi_o  (normal_phi_o),
    .user_o        (user_o)
  );

  logic accept, pop;
  assign accept = valid_i & ready_o;
  assign pop    = valid_o & ready_i;

  // The decode of DATAPATH.md decode_texel: theta << (A - 2 - T), phi << (A - P).
  function automatic logic [2*AngleBits-1:0] decode(input logic [WordBits-1:0] word);
    logic [AngleBits-1:0] theta, phi;
    theta = AngleBits'(word[TexelPhiBits +: TexelThetaBits]) << (AngleBits - 2 - TexelThetaBits);
    phi   = AngleBits'(word[0 +: TexelPhiBits]) << (AngleBits - TexelPhiBits);
    decode = {theta, phi};
  endfunction

  // ---------------------------------------------------------------- protocol
  initial assume (!rst_ni);

  logic                 running_q;  // a cycle after reset has passed
  logic                 in_stalled_q, req_stalled_q, out_stalled_q;
  logic [InWidth-1:0]   in_q;
  logic [CoordBits-1:0] width_q;
  logic [AddrBits-1:0]  req_addr_q;
  logic [OutWidth-1:0]  out_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      running_q     <= 1'b0;
      in_stalled_q  <= 1'b0;
      req_stalled_q <= 1'b0;
      out_stalled_q <= 1'b0;
    end else begin
      running_q     <= 1'b1;
      in_stalled_q  <= valid_i & ~ready_o;
      req_stalled_q <= req_valid_o & ~req_ready_i;
      out_stalled_q <= valid_o & ~ready_i;
    end
  end
  always_ff @(posedge clk_i) begin
    in_q       <= {texel_i_i, texel_j_i, user_i};
    width_q    <= tex_width_i;
    req_addr_q <= req_addr_o;
    out_q      <= {normal_theta_o, normal_phi_o, user_o};
  end

  // ---------------------------------------------------------------- ghosts
  logic [GhostWidth-1:0] items_d, items_q;              // accepted, not popped
  logic [GhostWidth-1:0] outstanding_d, outstanding_q;  // requests without a response
  // the tracked fragment
  logic                  tracking_d, tracking_q;
  logic [1:0]            phase_d, phase_q;  // 0 waiting for its response, 1 at the tail, 2 in the FIFO
  logic [GhostWidth-1:0] resp_ahead_d, resp_ahead_q, pop_ahead_d, pop_ahead_q;
  logic [UserWidth-1:0]  user_d, user_q;
  logic [WordBits-1:0]   word_d, word_q;
  logic                  start, tracked_pop;
  logic [GhostWidth-1:0] resp_ahead_now;
  assign start          = accept & track_i & ~tracking_q;
  assign resp_ahead_now = tracking_q ? resp_ahead_q : outstanding_q;
  assign tracked_pop    = tracking_q & pop & (pop_ahead_q == '0);

  always_comb begin
    items_d       = items_q + GhostWidth'(accept) - GhostWidth'(pop);
    outstanding_d = outstanding_q + GhostWidth'(accept) - GhostWidth'(resp_valid_i);
    tracking_d    = tracking_q;
    phase_d       = phase_q;
    resp_ahead_d  = resp_ahead_q;
    pop_ahead_d   = pop_ahead_q;
    user_d        = user_q;
    word_d        = word_q;
    if (start) begin
      tracking_d  = 1'b1;
      phase_d     = 2'd0;
      pop_ahead_d = items_q - GhostWidth'(pop);
      user_d      = user_i;
    end
    if ((start || tracking_q) && (start || phase_q == 2'd0)) begin
      resp_ahead_d = resp_ahead_now;
      if (resp_valid_i) begin
        if (resp_ahead_now == '0) begin
          phase_d = 2'd1;
          word_d  = resp_data_i;
        end else begin
          resp_ahead_d = resp_ahead_now - 1'b1;
        end
      end
    end
    if (tracking_q) begin
      if (phase_q == 2'd1) phase_d = 2'd2;
      if (pop) begin
        if (pop_ahead_q == '0) tracking_d = 1'b0;
        else pop_ahead_d = pop_ahead_q - 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      items_q       <= '0;
      outstanding_q <= '0;
      tracking_q    <= 1'b0;
      phase_q       <= 2'd0;
      resp_ahead_q  <= '0;
      pop_ahead_q   <= '0;
    end else begin
      items_q       <= items_d;
      outstanding_q <= outstanding_d;
      tracking_q    <= tracking_d;
      phase_q       <= phase_d;
      resp_ahead_q  <= resp_ahead_d;
      pop_ahead_q   <= pop_ahead_d;
    end
  end
  always_ff @(posedge clk_i) begin
    user_q <= user_d;
    word_q <= word_d;
  end

  always_comb begin
    if (rst_ni) begin
      if (in_stalled_q) assume (valid_i && {texel_i_i, texel_j_i, user_i} == in_q);
      if (running_q) assume (tex_width_i == width_q);
      // in order, one per cycle, never ahead of its request
      assume (!resp_valid_i || outstanding_q != '0 || accept);
    end
  end

  // ---------------------------------------------------------------- properties
  logic [UserWidth-1:0] waiting_at, waiting_head;
  logic [OutWidth-1:0]  out_at;
  logic [GhostWidth-1:0] waiting_index;
  assign waiting_index = pop_ahead_q - GhostWidth'(probe_out_count);
  assign waiting_head  = probe_waiting[0 +: UserWidth];
  always_comb begin
    waiting_at = '0;
    out_at     = '0;
    for (int i = 0; i < Depth; i++) begin
      if (waiting_index == GhostWidth'(i)) waiting_at = probe_waiting[i*UserWidth +: UserWidth];
      if (pop_ahead_q == GhostWidth'(i)) out_at = probe_out[i*OutWidth +: OutWidth];
    end
  end

  logic park;
  assign park = probe_response_valid & (probe_out_count != '0 | ~ready_i);

  always_comb begin
    if (rst_ni) begin
      // the credits: fragments accepted and not popped, at most Depth, and
      // exactly those waiting for a response, in the response register and
      // in the output FIFO (free credits + fragments in flight = Depth)
      a_credits_ghost:  assert (GhostWidth'(probe_in_flight) == items_q);
      a_credits_bound:  assert (items_q <= GhostWidth'(Depth));
      a_credits_inside: assert (items_q == outstanding_q + GhostWidth'(probe_response_valid) +
                                          GhostWidth'(probe_out_count));
      // the waiting FIFO holds the fragments whose response is outstanding or
      // in the register; it never overflows (its ready is not looked at) and
      // a response always finds its fragment
      a_waiting_count:  assert (GhostWidth'(probe_waiting_count) ==
                                outstanding_q + GhostWidth'(probe_response_valid));
      a_waiting_room:   assert (!accept || probe_waiting_count != CountWidth'(Depth));
      a_resp_fragment:  assert (!probe_response_valid || probe_waiting_count != '0);
      // the output FIFO never overflows
      a_out_room:       assert (!park || probe_out_count != CountWidth'(Depth));
      // the handshakes: ready_o is the credit and the memory's ready; the
      // request is the fragment's while a credit is free; responses are
      // always taken
      a_ready:          assert (ready_o == (items_q < GhostWidth'(Depth) && req_ready_i));
      a_req_valid:      assert (req_valid_o == (valid_i && items_q < GhostWidth'(Depth)));
      a_req_addr:       assert (!req_valid_o || req_addr_o ==
                                AddrBits'((32'(texel_j_i) * 32'(tex_width_i) + 32'(texel_i_i)) *
                                          TexelBytes));
      a_resp_ready:     assert (resp_ready_o);
      a_out_empty:      assert (valid_o == (probe_out_count != '0 || probe_response_valid));
      a_out_stable:     assert (!out_stalled_q || (valid_o &&
                                {normal_theta_o, normal_phi_o, user_o} == out_q));
      a_req_stable:     assert (!req_stalled_q || (req_valid_o && req_addr_o == req_addr_q));
      // the tracked fragment leaves with its own fields and its own texel
      a_tracked_out:    assert (!tracked_pop || (phase_q != 2'd0 &&
                                {normal_theta_o, normal_phi_o, user_o} == {decode(word_q), user_q}));
      a_tracked_in:     assert (!tracking_q || pop_ahead_q < items_q);
      // where it is (the invariants that make the proof inductive)
      a_track_waiting:  assert (!(tracking_q && phase_q == 2'd0) ||
                                (resp_ahead_q < outstanding_q &&
                                 pop_ahead_q == GhostWidth'(probe_out_count) +
                                                GhostWidth'(probe_response_valid) + resp_ahead_q &&
                                 waiting_at == user_q));
      a_track_tail:     assert (!(tracking_q && phase_q == 2'd1) ||
                                (probe_response_valid && pop_ahead_q == GhostWidth'(probe_out_count) &&
                                 probe_response_word == word_q && waiting_head == user_q));
      a_track_fifo:     assert (!(tracking_q && phase_q == 2'd2) ||
                                (pop_ahead_q < GhostWidth'(probe_out_count) &&
                                 out_at == {decode(word_q), user_q}));
      a_phase:          assert (phase_q != 2'd3);
    end
  end
  // Reachability (scripts/formal runs these as covers): the assumptions
  // leave the corners the properties are about reachable, so no proof above
  // holds only because the harness never gets there.
  always_comb begin
    if (rst_ni) begin
      c_all_out:    cover (outstanding_q == GhostWidth'(Depth) && valid_i && !ready_o);
      c_same_cycle: cover (start && resp_valid_i && outstanding_q == '0);
      c_via_fifo:   cover (tracked_pop && phase_q == 2'd2 && items_q == GhostWidth'(Depth));
      c_req_stall:  cover (req_stalled_q && valid_i);
    end
  end

endmodule
