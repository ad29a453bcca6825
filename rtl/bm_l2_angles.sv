// L2 in the angle domain (DATAPATH.md section 2, `first_weight` and
// `interpolate_angles`; Ikedo and Ohbuchi), for one fragment per transfer:
// the angles (theta, phi) of l' and h' at the fragment, interpolated directly
// from the angles at the triangle's three vertices (A1 ran once per vertex,
// DATAPATH.md section 7), theta linearly, phi along the shortest arcs from
// vertex 0 so that it wraps at +-pi.
//
// Pipeline (Latency = 3 cycles, one fragment per cycle):
//   1 weights      w0 = max(0, 2^W - w1 - w2) (raw, u1.W), as bm_l2_interpolate;
//                  the arcs d_k = wrap_A(phi_k - phi_0), k = 1, 2 (A bits
//                  signed, the subtraction modulo 2^A)
//   2 interpolate  theta_acc = w0 theta_0 + w1 theta_1 + w2 theta_2, exact,
//                  unsigned, W fraction bits, W + A + 2 bits wide;
//                  arc_acc = w1 d_1 + w2 d_2 modulo 2^(W + A) (W + A bits)
//   3 narrow       theta = round(theta_acc, W, InterpRounding), A + 2 bits
//                  unsigned; phi = wrap_A(phi_0 + round(arc_acc, W,
//                  InterpRounding)), A bits signed
// (W = BaryFracBits, A = AngleBits.) The same three stages as
// bm_l2_interpolate, with ten W+1 by A multipliers (three per theta, two per
// phi) instead of eighteen W+1 by V; the default microarchitecture.l2 =
// {latency 3, ii 1} holds for either domain.
//
// Widths. Every w_k is below 2^(W+1) (u1.W), and w0 is zero whenever
// w1 + w2 > 2^W, so sum_k w_k < 2^(W+2) and theta_acc < 2^(W+2) 2^A; its
// rounding is below 2^(A+2). The model neither saturates nor wraps theta
// (interpolate_angles has no counter for L2 in this domain), so theta_o is
// A + 2 bits wide and carries the model's value exactly for every input the
// ports can hold. Within the hardware's contract it needs fewer: A1 gives
// theta in [0, 2^(A-1)], so with w1 + w2 <= 2^W the result stays in
// [0, 2^(A-1)], and a fragment just outside its triangle (weights a few LSB
// above one) ends a few LSB above that, still inside A bits; only weights
// well above one reach the top two bits. A3 reads theta modulo 2^A
// (cos(wrap_A(theta_n -+ theta_v))), so its low A bits are all A3 needs.
// phi is wanted modulo 2^A only, and round(x, W) modulo 2^A depends only on
// x modulo 2^(W+A) (the floor, the half and sticky bits and, for convergent,
// the quotient's parity are all in those bits), so arc_acc is held modulo
// 2^(W+A), as A1 holds its phi accumulator modulo a full turn.
//
// Port layout. light_theta_i and light_phi_i hold theta and phi of l'_k at
// vertex k in the field [k A +: A] (k = 0, 1, 2), half_theta_i and half_phi_i
// those of h'_k; theta is an unsigned A-bit binary angle (A1's, [0, 2^(A-1)]
// = [0, pi], any A-bit value accepted), phi a signed one ([-pi, pi)). w1_i
// and w2_i are u1.W. light_theta_o and half_theta_o are unsigned, A + 2 bits
// (see Widths); light_phi_o and half_phi_o are signed binary angles.
// The port names follow bm_a3_shade's light_/half_theta/phi.
//
// Parameters: the defaults are bm_pkg's, which are the parameter set's
// (params.hpp: host.bary_frac_bits, angular_unit.angle_bits,
// light_unit.interp_rounding); other sets are passed with -G.
//
// Handshake: as bm_l2_interpolate. The whole pipeline advances when its
// output register is empty or being taken: ready_o = ready_i | ~valid_o.
module bm_l2_angles #(
  parameter int unsigned BaryFracBits   = bm_pkg::DefaultBaryFracBits,
  parameter int unsigned AngleBits      = bm_pkg::DefaultAngleBits,
  parameter int unsigned InterpRounding = bm_pkg::DefaultInterpRounding,
  parameter int unsigned UserWidth      = 1
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      valid_i,
  output logic                      ready_o,
  input  logic [3*AngleBits-1:0]    light_theta_i,
  input  logic [3*AngleBits-1:0]    light_phi_i,
  input  logic [3*AngleBits-1:0]    half_theta_i,
  input  logic [3*AngleBits-1:0]    half_phi_i,
  input  logic [BaryFracBits:0]     w1_i,
  input  logic [BaryFracBits:0]     w2_i,
  input  logic [UserWidth-1:0]      user_i,
  output logic                      valid_o,
  input  logic                      ready_i,
  output logic [AngleBits+1:0]      light_theta_o,
  output logic [AngleBits-1:0]      light_phi_o,
  output logic [AngleBits+1:0]      half_theta_o,
  output logic [AngleBits-1:0]      half_phi_o,
  output logic [UserWidth-1:0]      user_o
);

  localparam int unsigned Latency = bm_pkg::L2Latency;

  localparam int unsigned W             = BaryFracBits;
  localparam int unsigned A             = AngleBits;
  localparam int unsigned WeightBits    = W + 1;      // u1.W
  localparam int unsigned ThetaAccWidth = W + A + 2;  // unsigned, exact
  localparam int unsigned ArcAccWidth   = W + A;      // modulo 2^(W+A)
  localparam int unsigned ThetaOutBits  = A + 2;

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  // ---------------------------------------------------------------- 1 weights
  // As bm_l2_interpolate: 2^W - w1 - w2 lies in (-2^(W+2), 2^W]; after the
  // clamp at zero it fits u1.W, so bit W + 1 is always zero.
  logic signed [W+2:0]     w0_wide;
  logic [WeightBits-1:0]   w0;
  assign w0_wide = (W + 3)'(1 << W) - (W + 3)'(w1_i) - (W + 3)'(w2_i);
  assign w0      = w0_wide[W+2] ? '0 : w0_wide[W:0];
  logic unused_w0_top;
  assign unused_w0_top = w0_wide[W+1];

  logic                  valid_d, valid_q;  // stage 1
  logic [WeightBits-1:0] w0_d, w0_q, w1_d, w1_q, w2_d, w2_q;
  logic [UserWidth-1:0]  user_d, user_q;

  logic                  valid_q2_d, valid_q2;  // stage 2
  logic [UserWidth-1:0]  user_q2_d, user_q2;

  logic                  valid_q3_d, valid_q3;  // stage 3
  logic [UserWidth-1:0]  user_q3_d, user_q3;

  // Vector 0 is l', vector 1 is h'.
  for (genvar i = 0; i < 2; i++) begin : g_vector
    localparam bit IsHalf = i == 1;

    logic [3*A-1:0] theta_in, phi_in;
    if (IsHalf) begin : g_h_in
      assign theta_in = half_theta_i;
      assign phi_in   = half_phi_i;
    end else begin : g_l_in
      assign theta_in = light_theta_i;
      assign phi_in   = light_phi_i;
    end

    // -------------------------------------------------------------- 1 arcs
    // The difference of two A-bit angles taken in A bits is wrap_A of it:
    // the shortest signed arc from phi_0.
    logic signed [A-1:0] arc1, arc2;
    assign arc1 = phi_in[1*A +: A] - phi_in[0 +: A];
    assign arc2 = phi_in[2*A +: A] - phi_in[0 +: A];

    logic [3*A-1:0]      theta_d, theta_q;
    logic signed [A-1:0] phi0_d, phi0_q, arc1_d, arc1_q, arc2_d, arc2_q;

    // -------------------------------------------------------------- 2 interpolate
    logic [A-1:0] theta0, theta1, theta2;
    assign theta0 = theta_q[0 +: A];
    assign theta1 = theta_q[1*A +: A];
    assign theta2 = theta_q[2*A +: A];

    // Unsigned: each w_k theta_k < 2^(W+1) 2^A, and the weights sum to less
    // than 2^(W+2) (see Widths), so the sum is below 2^(W+A+2).
    logic [ThetaAccWidth-1:0] theta_acc;
    assign theta_acc = ThetaAccWidth'(w0_q) * ThetaAccWidth'(theta0)
                     + ThetaAccWidth'(w1_q) * ThetaAccWidth'(theta1)
                     + ThetaAccWidth'(w2_q) * ThetaAccWidth'(theta2);

    // Modulo 2^(W+A): the products and their sum keep only the bits that
    // decide phi modulo 2^A.
    logic signed [ArcAccWidth-1:0] arc_acc;
    assign arc_acc = ArcAccWidth'($signed({1'b0, w1_q})) * ArcAccWidth'(arc1_q)
                   + ArcAccWidth'($signed({1'b0, w2_q})) * ArcAccWidth'(arc2_q);

    logic [ThetaAccWidth-1:0]      theta_acc_d, theta_acc_q;
    logic signed [ArcAccWidth-1:0] arc_acc_d, arc_acc_q;
    logic signed [A-1:0]           phi0_q2_d, phi0_q2;

    // -------------------------------------------------------------- 3 narrow
    // theta: round the unsigned sum (a zero bit on top) to A + 2 bits; the
    // bits bm_align drops are zero, i.e. copies of the sign.
    logic signed [ThetaOutBits:0] theta_rounded;
    bm_align #(
      .InWidth (ThetaAccWidth + 1),
      .FromFrac(W),
      .ToFrac  (0),
      .Mode    (InterpRounding),
      .OutWidth(ThetaOutBits + 1)
    ) u_theta_round (
      .value_i($signed({1'b0, theta_acc_q})),
      .value_o(theta_rounded)
    );
    logic unused_theta_sign;
    assign unused_theta_sign = theta_rounded[ThetaOutBits];

    // phi: the rounded arc (A + 1 bits) is wanted modulo 2^A, so its top bit
    // goes; adding it to phi_0 in A bits is the final wrap_A.
    logic signed [A:0] arc_rounded;
    bm_round #(
      .InWidth(ArcAccWidth),
      .Shift  (W),
      .Mode   (InterpRounding)
    ) u_arc_round (
      .value_i(arc_acc_q),
      .value_o(arc_rounded)
    );
    logic unused_arc_turn;
    assign unused_arc_turn = arc_rounded[A];

    logic [ThetaOutBits-1:0] theta_out_d, theta_out_q;
    logic signed [A-1:0]     phi_out_d, phi_out_q;

    always_comb begin
      theta_d     = theta_q;
      phi0_d      = phi0_q;
      arc1_d      = arc1_q;
      arc2_d      = arc2_q;
      theta_acc_d = theta_acc_q;
      arc_acc_d   = arc_acc_q;
      phi0_q2_d   = phi0_q2;
      theta_out_d = theta_out_q;
      phi_out_d   = phi_out_q;
      if (advance) begin
        // 1
        theta_d = theta_in;
        phi0_d  = phi_in[0 +: A];
        arc1_d  = arc1;
        arc2_d  = arc2;
        // 2
        theta_acc_d = theta_acc;
        arc_acc_d   = arc_acc;
        phi0_q2_d   = phi0_q;
        // 3
        theta_out_d = theta_rounded[ThetaOutBits-1:0];
        phi_out_d   = phi0_q2 + arc_rounded[A-1:0];
      end
    end

    // Data registers need no reset: nothing reads them while their valid is low.
    always_ff @(posedge clk_i) begin
      theta_q     <= theta_d;
      phi0_q      <= phi0_d;
      arc1_q      <= arc1_d;
      arc2_q      <= arc2_d;
      theta_acc_q <= theta_acc_d;
      arc_acc_q   <= arc_acc_d;
      phi0_q2     <= phi0_q2_d;
      theta_out_q <= theta_out_d;
      phi_out_q   <= phi_out_d;
    end

    if (IsHalf) begin : g_half_out
      assign half_theta_o = theta_out_q;
      assign half_phi_o   = phi_out_q;
    end else begin : g_light_out
      assign light_theta_o = theta_out_q;
      assign light_phi_o   = phi_out_q;
    end
  end

  always_comb begin
    valid_d    = valid_q;
    w0_d       = w0_q;
    w1_d       = w1_q;
    w2_d       = w2_q;
    user_d     = user_q;
    valid_q2_d = valid_q2;
    user_q2_d  = user_q2;
    valid_q3_d = valid_q3;
    user_q3_d  = user_q3;
    if (advance) begin
      // 1
      valid_d = valid_i;
      w0_d    = w0;
      w1_d    = w1_i;
      w2_d    = w2_i;
      user_d  = user_i;
      // 2
      valid_q2_d = valid_q;
      user_q2_d  = user_q;
      // 3
      valid_q3_d = valid_q2;
      user_q3_d  = user_q2;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q  <= 1'b0;
      valid_q2 <= 1'b0;
      valid_q3 <= 1'b0;
    end else begin
      valid_q  <= valid_d;
      valid_q2 <= valid_q2_d;
      valid_q3 <= valid_q3_d;
    end
  end

  always_ff @(posedge clk_i) begin
    w0_q    <= w0_d;
    w1_q    <= w1_d;
    w2_q    <= w2_d;
    user_q  <= user_d;
    user_q2 <= user_q2_d;
    user_q3 <= user_q3_d;
  end

  assign valid_o = valid_q3;
  assign user_o  = user_q3;

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({light_theta_i, light_phi_i, half_theta_i, half_phi_i, w1_i, w2_i, user_i})),
    .OutWidth($bits({light_theta_o, light_phi_o, half_theta_o, half_phi_o, user_o})),
    .Limit   (Latency),
    .Unit    ("bm_l2_angles"),
    .Items   ("fragments")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({light_theta_i, light_phi_i, half_theta_i, half_phi_i, w1_i, w2_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({light_theta_o, light_phi_o, half_theta_o, half_phi_o, user_o})
  );
`endif

endmodule
