// A2 with filtering (DATAPATH.md section 5a, TIMING.md section 4): fetch
// and blend. Each fragment's footprint (bm_a2_taps: 4 texel words, or 8 for
// trilinear across two levels) goes to the texture memory on consecutive
// cycles; the vector texels come back in order and are blended exactly; the
// blend is converted to the texel's angles (bm_vector_to_angles) in the
// cycle its last texel is in the response register.
//
// Timing. The stage takes fragment k on cycle a when it has a credit (fewer
// than Depth fragments accepted and not yet popped) and every request of
// the fragments before has been handed over:
//   a[k] = max(in[k], a[k-1] + n[k-1], acc[last request of k-1] + 1, p[k-D] + 1)
// Tap m of the fragment is on the port from max(a + m, acc[m-1] + 1) until
// the memory takes it (acc[m], req_ready_i high), m = 0 .. n - 1, in the
// footprint's order (finer level first, rows j0, j0 + 1, columns i0,
// i0 + 1 in each row): tap 0 combinationally from the fragment's fields on
// the accept, every later cycle from the footprint registered then. With a
// memory that takes every request at once (the private port) tap m goes out
// on a + m. The memory hands each response over one cycle before the
// response register holds it (TIMING.md sections 4 and 11.5); the fragment
// is at the output from the cycle r[k] its last texel is in the register,
// where it waits in the output FIFO until A3 takes it, p[k] = a[A3][k].
//
// Datapath. Texel word: x | y << V | z << 2V, three s1.(V-1) components.
// Per response, the tap's weight (row weight x column weight x level weight,
// 2U + Lambda fraction bits, from the fractions kept with the fragment)
// times each component is added to the accumulator (cleared by the tap 0):
// acc has V - 1 + 2U + Lambda fraction bits and V + 2U + Lambda + 3 bits in
// all, exact. The byte address of a tap is
//   base[L] + (j * W_L + i) * TexelBytes,   TexelBytes a power of two,
// with the level bases a frame constant (tex_base_i, AddrBits per level).
//
// Structure. bm_credits counts the credits. A fragment's other fields
// (user_i) and its footprint's fractions and level weights wait in a FIFO of
// Depth entries from the accept to its last response; the accumulator and
// the converted angles with the head of that FIFO form the tail item of
// bm_stage_output. Credits bound the fragments inside to Depth, so neither
// FIFO overflows and resp_ready_o is always high.
module bm_a2_filter #(
  parameter int unsigned CoordBits        = 16,  // texture sizes and texel indices
  parameter int unsigned AddrBits         = 32,  // byte address
  parameter int unsigned TexelBytes       = 4,   // model::texel_bytes
  parameter int unsigned LevelBits        = 5,   // level indices and count
  parameter int unsigned MaxLevels        = 16,  // entries of tex_base_i
  parameter int unsigned TexelVectorBits  = 8,   // host.texel_vector_bits (V)
  parameter int unsigned UvFracBits       = 16,  // host.uv_frac_bits (U)
  parameter int unsigned LodFracBits      = 4,   // host.lod_frac_bits (Lambda)
  parameter bit          Trilinear        = 1'b0,
  parameter int unsigned AngleBits        = bm_pkg::DefaultAngleBits,
  parameter int unsigned CordicIterations = bm_pkg::DefaultCordicIterations,
  parameter int unsigned CordicFracBits   = bm_pkg::DefaultCordicFracBits,
  parameter int unsigned CordicGuardBits  = bm_pkg::DefaultCordicGuardBits,
  parameter int unsigned CordicRounding   = bm_pkg::DefaultCordicRounding,
  parameter int unsigned Depth            = 24,  // microarchitecture.a2_fifo_depth
  parameter int unsigned UserWidth        = 1,
  parameter              AtanFile         = "bm_atan.memh",
  parameter              GainFile         = "bm_gain.memh"
) (
  input  logic                            clk_i,
  input  logic                            rst_ni,
  // fragments from A1
  input  logic                            valid_i,
  output logic                            ready_o,
  input  logic [UvFracBits:0]             u_i,
  input  logic [UvFracBits:0]             v_i,
  input  logic [LodFracBits+3:0]          lod_i,
  input  logic [UserWidth-1:0]            user_i,
  // the texture, constant over a frame
  input  logic [CoordBits-1:0]            tex_width_i,
  input  logic [CoordBits-1:0]            tex_height_i,
  input  logic [LevelBits-1:0]            tex_levels_i,
  input  logic                            tex_wrap_i,
  input  logic [MaxLevels*AddrBits-1:0]   tex_base_i,
  // texture memory requests
  output logic                            req_valid_o,
  input  logic                            req_ready_i,
  output logic [AddrBits-1:0]             req_addr_o,
  // texture memory responses, in request order
  input  logic                            resp_valid_i,
  output logic                            resp_ready_o,
  input  logic [8*TexelBytes-1:0]         resp_data_i,
  // fragments to A3
  output logic                            valid_o,
  input  logic                            ready_i,
  output logic [AngleBits-1:0]            normal_theta_o,
  output logic [AngleBits-1:0]            normal_phi_o,
  output logic [UserWidth-1:0]            user_o
);

  localparam int unsigned CountWidth  = $clog2(Depth + 1);
  localparam int unsigned WordBits    = 8 * TexelBytes;
  localparam int unsigned ByteShift   = $clog2(TexelBytes);
  localparam int unsigned V           = TexelVectorBits;
  localparam int unsigned U           = UvFracBits;
  localparam int unsigned WeightBits  = 2 * U + LodFracBits + 1;  // u1.(2U + Lambda)
  localparam int unsigned AccBits     = V + 2 * U + LodFracBits + 3;
  localparam int unsigned AccFrac     = V - 1 + 2 * U + LodFracBits;
  // Per level: level index, width, two columns, two rows.
  localparam int unsigned GeomWidth   = LevelBits + 5 * CoordBits;
  // The fractions and level weights of both levels, and whether there are two.
  localparam int unsigned WeightsWidth = 4 * U + 2 * (LodFracBits + 1) + 1;
  localparam int unsigned EntryWidth  = WeightsWidth + UserWidth;
  localparam int unsigned OutWidth    = 2 * AngleBits + UserWidth;

  // ---------------------------------------------------------------- footprint
  logic                         taps_two;
  logic [2*LevelBits-1:0]       taps_level;
  logic [2*CoordBits-1:0]       taps_width, taps_column0, taps_column1, taps_row0, taps_row1;
  logic [2*U-1:0]               taps_a, taps_b;
  logic [2*LodFracBits+1:0]     taps_level_weight;

  bm_a2_taps #(
    .CoordBits  (CoordBits),
    .LevelBits  (LevelBits),
    .UvFracBits (UvFracBits),
    .LodFracBits(LodFracBits),
    .Trilinear  (Trilinear)
  ) u_taps (
    .u_i           (u_i),
    .v_i           (v_i),
    .lod_i         (lod_i),
    .tex_width_i   (tex_width_i),
    .tex_height_i  (tex_height_i),
    .tex_levels_i  (tex_levels_i),
    .tex_wrap_i    (tex_wrap_i),
    .two_levels_o  (taps_two),
    .level_o       (taps_level),
    .level_width_o (taps_width),
    .column0_o     (taps_column0),
    .column1_o     (taps_column1),
    .row0_o        (taps_row0),
    .row1_o        (taps_row1),
    .frac_a_o      (taps_a),
    .frac_b_o      (taps_b),
    .level_weight_o(taps_level_weight)
  );

  logic [2*GeomWidth-1:0] taps_geometry;
  for (genvar l = 0; l < 2; l++) begin : g_geometry
    assign taps_geometry[l*GeomWidth +: GeomWidth] = {
      taps_level[l*LevelBits +: LevelBits], taps_width[l*CoordBits +: CoordBits],
      taps_column0[l*CoordBits +: CoordBits], taps_column1[l*CoordBits +: CoordBits],
      taps_row0[l*CoordBits +: CoordBits], taps_row1[l*CoordBits +: CoordBits]};
  end

  // ---------------------------------------------------------------- credits
  logic accept, pop, credit_free;
  logic [CountWidth-1:0] in_flight;
  logic busy_q;  // requests of the last fragment are still to be handed over

  // The fragment is taken whether or not the memory takes its first request
  // in the same cycle (TIMING.md section 4), so ready_o does not depend on
  // req_ready_i.
  assign ready_o = credit_free & ~busy_q;
  assign accept  = valid_i & ready_o;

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

  // ---------------------------------------------------------------- requests
  logic                   busy_d;
  logic [2:0]             tap_d, tap_q;    // the tap on the port while busy (0: not yet taken)
  logic [2:0]             last_d, last_q;  // n - 1
  logic [2*GeomWidth-1:0] geometry_d, geometry_q;
  logic                   issue;

  assign req_valid_o = busy_q | accept;
  assign issue       = req_valid_o & req_ready_i;

  // The tap on the port: tap 0 of the arriving fragment, or the next tap of
  // the registered footprint.
  logic [2:0]             port_tap;
  logic [2*GeomWidth-1:0] port_geometry;
  assign port_tap      = busy_q ? tap_q : 3'd0;
  assign port_geometry = busy_q ? geometry_q : taps_geometry;

  logic [LevelBits-1:0] port_level;
  logic [CoordBits-1:0] port_width, port_column0, port_column1, port_row0, port_row1;
  assign {port_level, port_width, port_column0, port_column1, port_row0, port_row1} =
      port_geometry[port_tap[2]*GeomWidth +: GeomWidth];

  logic [CoordBits-1:0]   port_column, port_row;
  logic [2*CoordBits-1:0] port_row_start;
  logic [AddrBits-1:0]    port_index, port_base;
  assign port_column    = port_tap[0] ? port_column1 : port_column0;
  assign port_row       = port_tap[1] ? port_row1 : port_row0;
  assign port_row_start = port_row * port_width;
  assign port_index     = AddrBits'(port_row_start) + AddrBits'(port_column);
  assign port_base      = tex_base_i[port_level*AddrBits +: AddrBits];
  assign req_addr_o     = port_base + (port_index << ByteShift);

  always_comb begin
    busy_d     = busy_q;
    tap_d      = tap_q;
    last_d     = last_q;
    geometry_d = geometry_q;
    if (accept) begin
      busy_d     = 1'b1;
      tap_d      = issue ? 3'd1 : 3'd0;
      last_d     = taps_two ? 3'd7 : 3'd3;
      geometry_d = taps_geometry;
    end else if (busy_q && issue) begin
      tap_d = tap_q + 3'd1;
      if (tap_q == last_q) busy_d = 1'b0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
    end else begin
      busy_q <= busy_d;
    end
  end

  // Data registers need no reset: nothing reads them while busy_q is low.
  always_ff @(posedge clk_i) begin
    tap_q      <= tap_d;
    last_q     <= last_d;
    geometry_q <= geometry_d;
  end

  // ---------------------------------------------------------------- waiting
  logic                  waiting_valid;
  logic [EntryWidth-1:0] waiting_entry;
  logic                  last_response;
  // Credits keep the waiting FIFO from filling, so its ready is not needed.
  logic                  unused_waiting_ready;
  logic [CountWidth-1:0] waiting_count;

  bm_fifo #(
    .Width(EntryWidth),
    .Depth(Depth)
  ) u_waiting (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(accept),
    .ready_o(unused_waiting_ready),
    .data_i ({taps_two, taps_a, taps_b, taps_level_weight, user_i}),
    .valid_o(waiting_valid),
    .ready_i(last_response),
    .data_o (waiting_entry),
    .count_o(waiting_count)
  );

  logic                     head_two;
  logic [2*U-1:0]           head_a, head_b;
  logic [2*LodFracBits+1:0] head_level_weight;
  logic [UserWidth-1:0]     head_user;
  assign {head_two, head_a, head_b, head_level_weight, head_user} = waiting_entry;

  // ---------------------------------------------------------------- response
  logic                response_valid_d, response_valid_q;
  logic [WordBits-1:0] response_word_d, response_word_q;
  logic [2:0]          response_tap_d, response_tap_q;  // the tap in the register
  assign resp_ready_o = 1'b1;

  always_comb begin
    response_valid_d = resp_valid_i;
    response_word_d  = response_word_q;
    if (resp_valid_i) response_word_d = resp_data_i;
    response_tap_d = response_tap_q;
    if (response_valid_q) response_tap_d = last_response ? 3'd0 : response_tap_q + 3'd1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      response_valid_q <= 1'b0;
      response_tap_q   <= 3'd0;
    end else begin
      response_valid_q <= response_valid_d;
      response_tap_q   <= response_tap_d;
    end
  end

  always_ff @(posedge clk_i) begin
    response_word_q <= response_word_d;
  end

  assign last_response = response_valid_q && response_tap_q == (head_two ? 3'd7 : 3'd3);

  // ---------------------------------------------------------------- blend
  localparam logic [U:0] UvOne = (U + 1)'(1) << U;

  logic                     coarse, tap_row, tap_column;
  logic [U-1:0]             frac_a, frac_b;
  logic [U:0]               column_weight, row_weight;
  logic [LodFracBits:0]     level_weight;
  logic [WeightBits-1:0]    weight;
  assign coarse       = response_tap_q[2];
  assign tap_row      = response_tap_q[1];
  assign tap_column   = response_tap_q[0];
  assign frac_a       = head_a[coarse*U +: U];
  assign frac_b       = head_b[coarse*U +: U];
  assign column_weight = tap_column ? {1'b0, frac_a} : UvOne - {1'b0, frac_a};
  assign row_weight    = tap_row ? {1'b0, frac_b} : UvOne - {1'b0, frac_b};
  assign level_weight  = head_level_weight[coarse*(LodFracBits+1) +: (LodFracBits+1)];
  // At most 2^(2U + Lambda): the product fits WeightBits.
  assign weight = WeightBits'(row_weight) * WeightBits'(column_weight) * WeightBits'(level_weight);

  // One accumulator per component, each local to its generate block.
  for (genvar c = 0; c < 3; c++) begin : g_component
    logic signed [V-1:0]       texel;
    logic signed [AccBits-1:0] weight_wide, texel_wide, product, sum, acc_d, acc_q;
    assign texel       = response_word_q[c*V +: V];
    assign weight_wide = $signed(AccBits'(weight));
    assign texel_wide  = AccBits'(texel);
    assign product     = weight_wide * texel_wide;
    assign sum         = (response_tap_q == 3'd0 ? '0 : acc_q) + product;
    assign acc_d       = response_valid_q ? sum : acc_q;
    always_ff @(posedge clk_i) begin
      acc_q <= acc_d;
    end
  end

  if (WordBits > 3 * V) begin : g_spare_bits
    logic unused_spare;
    assign unused_spare = ^response_word_q[WordBits-1:3*V];
  end

  // ---------------------------------------------------------------- convert
  logic [AngleBits-1:0] theta_angle, phi_angle;

  bm_vector_to_angles #(
    .BlendBits       (AccBits),
    .BlendFracBits   (AccFrac),
    .AngleBits       (AngleBits),
    .CordicIterations(CordicIterations),
    .CordicFracBits  (CordicFracBits),
    .CordicGuardBits (CordicGuardBits),
    .CordicRounding  (CordicRounding),
    .AtanFile        (AtanFile),
    .GainFile        (GainFile)
  ) u_convert (
    .x_i    (g_component[0].sum),
    .y_i    (g_component[1].sum),
    .z_i    (g_component[2].sum),
    .theta_o(theta_angle),
    .phi_o  (phi_angle)
  );

  logic [OutWidth-1:0] tail_data;
  assign tail_data = {theta_angle, phi_angle, head_user};

  // ---------------------------------------------------------------- output
  logic [OutWidth-1:0]   out_data;
  logic [CountWidth-1:0] out_fifo_count;

  bm_stage_output #(
    .Width(OutWidth),
    .Depth(Depth)
  ) u_output (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .tail_valid_i(last_response),
    .tail_data_i (tail_data),
    .valid_o     (valid_o),
    .ready_i     (ready_i),
    .data_o      (out_data),
    .count_o     (out_fifo_count)
  );

  assign pop = valid_o & ready_i;
  assign {normal_theta_o, normal_phi_o, user_o} = out_data;

`ifndef SYNTHESIS
  // Requests issued, responses not yet registered.
  localparam int unsigned OutstandingWidth = $clog2(8 * Depth + 1);
  logic [OutstandingWidth-1:0] outstanding_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      outstanding_q <= '0;
    end else begin
      outstanding_q <= outstanding_q + OutstandingWidth'(issue) -
                       OutstandingWidth'(resp_valid_i);
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      resp_valid_i |-> outstanding_q != '0 || issue)
    else $error("bm_a2_filter: a memory response with no request outstanding");
  assert property (@(posedge clk_i) disable iff (!rst_ni) response_valid_q |-> waiting_valid)
    else $error("bm_a2_filter: a texel with no fragment waiting for it");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      32'(in_flight) == 32'(waiting_count) + 32'(out_fifo_count))
    else $error("bm_a2_filter: credits do not match the fragments inside");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      req_valid_o && !req_ready_i |=> req_valid_o && $stable(req_addr_o))
    else $error("bm_a2_filter: request changed while the memory stalled it");
  assert property (@(posedge clk_i) disable iff (!rst_ni) busy_q |-> in_flight != '0)
    else $error("bm_a2_filter: issuing taps of no fragment");
`endif

endmodule
