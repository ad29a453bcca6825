// A1, vector to angles (DATAPATH.md section 3, `vector_to_angles`), for one
// vector: two vectoring CORDICs in series, shifts and adds only apart from the
// multiply by the CORDIC gain K.
//
// Pipeline (Latency = 2 CordicIterations + 3 cycles, one vector per cycle):
//   align   x, y, z to C fraction bits; half-turn pre-rotation of (x, y)
//           when x < 0; zero test of (x, y)                         1 stage
//   phi     vectoring CORDIC on (x, y): phi and rho = K |(x, y)|     n stages
//   scale   X = round(z K, C), Y = rho; quarter-turn pre-rotation
//           when X < 0; zero test of (X, Y); phi = 0 if (x, y) = 0  1 stage
//   theta   vectoring CORDIC on (X, Y)                               n stages
//   output  theta = clamp(round(theta_acc, G), 0, pi),
//           phi = wrap_A(round(phi_acc, G))                          1 stage
//
// Widths. The CORDIC datapath holds C fraction bits, four integer bits and a
// sign (C + 5): the inputs are below 2 in magnitude per component, so
// |(x, y, z)| < 2 sqrt(3), and two gains K < 1.65 keep every x, y below 9.4.
// The phi accumulator has A + G bits and wraps modulo a full turn: rounding
// commutes with adding multiples of 2^(A+G) and phi wraps at +-pi anyway. The
// theta accumulator lies in [-100, 190] degrees (a quarter turn plus the
// CORDIC's convergence range), so it gets one bit more, A + G + 1.
//
// Tables: atan[i] from AtanFile (bm_atan.memh, A + G bits per entry) and K_raw
// (u2.C, one entry) from GainFile (bm_gain.memh); both come from the shared
// generator (bm::model::make_tables), so the RTL and the model use the same
// entries. A one-entry ROM read at a constant address is folded into a
// constant by synthesis, so the multiplier is a constant multiplier.
//
// Handshake: valid/ready as in bm_cordic_vectoring; each of the five parts
// advances whenever its output register is empty or being taken, so valid_o is
// a register output and, without back-pressure, every vector leaves exactly
// Latency cycles after it was accepted.
module bm_a1_to_angles #(
  parameter int unsigned InBits           = bm_pkg::DefaultInterpBits,  // s2.(InBits-2)
  parameter int unsigned AngleBits        = bm_pkg::DefaultAngleBits,
  parameter int unsigned CordicIterations = bm_pkg::DefaultCordicIterations,
  parameter int unsigned CordicFracBits   = bm_pkg::DefaultCordicFracBits,
  parameter int unsigned CordicGuardBits  = bm_pkg::DefaultCordicGuardBits,
  parameter int unsigned CordicRounding   = bm_pkg::DefaultCordicRounding,
  parameter int unsigned UserWidth        = 1,
  parameter              AtanFile         = "bm_atan.memh",
  parameter              GainFile         = "bm_gain.memh"
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic                        valid_i,
  output logic                        ready_o,
  input  logic signed [InBits-1:0]    x_i,
  input  logic signed [InBits-1:0]    y_i,
  input  logic signed [InBits-1:0]    z_i,
  input  logic        [UserWidth-1:0] user_i,
  output logic                        valid_o,
  input  logic                        ready_i,
  output logic        [AngleBits-1:0] theta_o,  // unsigned, [0, 2^(A-1)] = [0, pi]
  output logic signed [AngleBits-1:0] phi_o,    // binary angle, [-pi, pi)
  output logic        [UserWidth-1:0] user_o
);

  localparam int unsigned Latency    = 2 * CordicIterations + bm_pkg::A1FixedStages;
  localparam int unsigned InFrac     = InBits - 2;
  localparam int unsigned Width      = CordicFracBits + 5;
  localparam int unsigned AtanBits   = AngleBits + CordicGuardBits;
  localparam int unsigned PhiWidth   = AtanBits;
  localparam int unsigned ThetaWidth = AtanBits + 1;
  localparam int unsigned GainBits   = CordicFracBits + 2;
  localparam int unsigned ProductWidth = Width + GainBits + 1;

  localparam logic signed [PhiWidth-1:0]   HalfTurn    = PhiWidth'(1) <<< (AtanBits - 1);
  localparam logic signed [ThetaWidth-1:0] QuarterTurn = ThetaWidth'(1) <<< (AtanBits - 2);
  localparam logic signed [AngleBits+1:0]  HalfCircle  = (AngleBits + 2)'(1) <<< (AngleBits - 1);

  // ---------------------------------------------------------------- align
  logic signed [Width-1:0] x_aligned, y_aligned, z_aligned;

  bm_align #(
    .InWidth (InBits),
    .FromFrac(InFrac),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_x (
    .value_i(x_i),
    .value_o(x_aligned)
  );

  bm_align #(
    .InWidth (InBits),
    .FromFrac(InFrac),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_y (
    .value_i(y_i),
    .value_o(y_aligned)
  );

  bm_align #(
    .InWidth (InBits),
    .FromFrac(InFrac),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_z (
    .value_i(z_i),
    .value_o(z_aligned)
  );

  logic                        align_ready;
  logic                        align_valid_d, align_valid_q;
  logic signed [Width-1:0]     align_x_d, align_x_q, align_y_d, align_y_q;
  logic signed [Width-1:0]     align_z_d, align_z_q;
  logic signed [PhiWidth-1:0]  align_phi_d, align_phi_q;
  logic                        align_zero_d, align_zero_q;
  logic        [UserWidth-1:0] align_user_d, align_user_q;
  logic                        phi_ready;

  assign align_ready = ~align_valid_q | phi_ready;
  assign ready_o     = align_ready;

  always_comb begin
    align_valid_d = align_valid_q;
    align_x_d     = align_x_q;
    align_y_d     = align_y_q;
    align_z_d     = align_z_q;
    align_phi_d   = align_phi_q;
    align_zero_d  = align_zero_q;
    align_user_d  = align_user_q;
    if (align_ready) begin
      align_valid_d = valid_i;
      align_z_d     = z_aligned;
      align_zero_d  = (x_aligned == '0) && (y_aligned == '0);
      align_user_d  = user_i;
      if (x_aligned[Width-1]) begin
        // A half turn brings (x, y) into the right half-plane, where the
        // CORDIC's +-99.9 degree range suffices.
        align_x_d   = -x_aligned;
        align_y_d   = -y_aligned;
        align_phi_d = HalfTurn;
      end else begin
        align_x_d   = x_aligned;
        align_y_d   = y_aligned;
        align_phi_d = '0;
      end
    end
  end

  // ---------------------------------------------------------------- phi
  localparam int unsigned PhiUserWidth = Width + 1 + UserWidth;

  logic                          phi_valid;
  logic signed [Width-1:0]       phi_rho;
  logic signed [PhiWidth-1:0]    phi_angle;
  logic        [PhiUserWidth-1:0] phi_user;
  logic                          scale_ready;

  bm_cordic_vectoring #(
    .Width     (Width),
    .Iterations(CordicIterations),
    .AtanBits  (AtanBits),
    .AngleWidth(PhiWidth),
    .UserWidth (PhiUserWidth),
    .AtanFile  (AtanFile)
  ) u_cordic_phi (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .valid_i    (align_valid_q),
    .ready_o    (phi_ready),
    .x_i        (align_x_q),
    .y_i        (align_y_q),
    .angle_i    (align_phi_q),
    .user_i     ({align_z_q, align_zero_q, align_user_q}),
    .valid_o    (phi_valid),
    .ready_i    (scale_ready),
    .magnitude_o(phi_rho),
    .angle_o    (phi_angle),
    .user_o     (phi_user)
  );

  logic signed [Width-1:0]     phi_z;
  logic                        phi_zero;
  logic        [UserWidth-1:0] phi_user_tag;
  assign {phi_z, phi_zero, phi_user_tag} = phi_user;

  // ---------------------------------------------------------------- scale
  logic [GainBits-1:0] gain_rom [0:0];
  initial begin
    $readmemh(GainFile, gain_rom);
  end

  logic signed [ProductWidth-1:0] z_times_gain;
  logic signed [Width-1:0]        z_scaled;
  assign z_times_gain = phi_z * $signed({1'b0, gain_rom[0]});

  bm_align #(
    .InWidth (ProductWidth),
    .FromFrac(2 * CordicFracBits),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_scaled (
    .value_i(z_times_gain),
    .value_o(z_scaled)
  );

  logic                         scale_valid_d, scale_valid_q;
  logic signed [Width-1:0]      scale_x_d, scale_x_q, scale_y_d, scale_y_q;
  logic signed [ThetaWidth-1:0] scale_theta_d, scale_theta_q;
  logic                         scale_zero_d, scale_zero_q;
  logic signed [PhiWidth-1:0]   scale_phi_d, scale_phi_q;
  logic        [UserWidth-1:0]  scale_user_d, scale_user_q;
  logic                         theta_ready;

  assign scale_ready = ~scale_valid_q | theta_ready;

  always_comb begin
    scale_valid_d = scale_valid_q;
    scale_x_d     = scale_x_q;
    scale_y_d     = scale_y_q;
    scale_theta_d = scale_theta_q;
    scale_zero_d  = scale_zero_q;
    scale_phi_d   = scale_phi_q;
    scale_user_d  = scale_user_q;
    if (scale_ready) begin
      scale_valid_d = phi_valid;
      scale_zero_d  = (z_scaled == '0) && (phi_rho == '0);
      // atan2(0, 0) = 0: the zero (x, y) part has no phi.
      scale_phi_d   = phi_zero ? '0 : phi_angle;
      scale_user_d  = phi_user_tag;
      if (z_scaled[Width-1]) begin
        // A quarter turn (X, Y) <- (Y, -X) makes X >= 0 for the CORDIC.
        scale_x_d     = phi_rho;
        scale_y_d     = -z_scaled;
        scale_theta_d = QuarterTurn;
      end else begin
        scale_x_d     = z_scaled;
        scale_y_d     = phi_rho;
        scale_theta_d = '0;
      end
    end
  end

  // ---------------------------------------------------------------- theta
  localparam int unsigned ThetaUserWidth = PhiWidth + 1 + UserWidth;

  logic                            theta_valid;
  logic signed [Width-1:0]         theta_magnitude;
  logic signed [ThetaWidth-1:0]    theta_angle;
  logic        [ThetaUserWidth-1:0] theta_user;
  logic                            out_ready;

  bm_cordic_vectoring #(
    .Width     (Width),
    .Iterations(CordicIterations),
    .AtanBits  (AtanBits),
    .AngleWidth(ThetaWidth),
    .UserWidth (ThetaUserWidth),
    .AtanFile  (AtanFile)
  ) u_cordic_theta (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .valid_i    (scale_valid_q),
    .ready_o    (theta_ready),
    .x_i        (scale_x_q),
    .y_i        (scale_y_q),
    .angle_i    (scale_theta_q),
    .user_i     ({scale_phi_q, scale_zero_q, scale_user_q}),
    .valid_o    (theta_valid),
    .ready_i    (out_ready),
    .magnitude_o(theta_magnitude),
    .angle_o    (theta_angle),
    .user_o     (theta_user)
  );

  logic signed [PhiWidth-1:0]  theta_phi;
  logic                        theta_zero;
  logic        [UserWidth-1:0] theta_user_tag;
  assign {theta_phi, theta_zero, theta_user_tag} = theta_user;

  // The magnitude K^2 |v| is not needed.
  logic unused_theta_magnitude;
  assign unused_theta_magnitude = ^theta_magnitude;

  // ---------------------------------------------------------------- output
  logic signed [ThetaWidth-1:0] theta_acc;
  logic signed [AngleBits+1:0]  theta_rounded;
  logic signed [AngleBits:0]    phi_rounded;
  assign theta_acc = theta_zero ? '0 : theta_angle;

  bm_round #(
    .InWidth(ThetaWidth),
    .Shift  (CordicGuardBits),
    .Mode   (CordicRounding)
  ) u_round_theta (
    .value_i(theta_acc),
    .value_o(theta_rounded)
  );

  bm_round #(
    .InWidth(PhiWidth),
    .Shift  (CordicGuardBits),
    .Mode   (CordicRounding)
  ) u_round_phi (
    .value_i(theta_phi),
    .value_o(phi_rounded)
  );

  logic                        out_valid_d, out_valid_q;
  logic        [AngleBits-1:0] out_theta_d, out_theta_q;
  logic signed [AngleBits-1:0] out_phi_d, out_phi_q;
  logic        [UserWidth-1:0] out_user_d, out_user_q;

  assign out_ready = ~out_valid_q | ready_i;

  always_comb begin
    out_valid_d = out_valid_q;
    out_theta_d = out_theta_q;
    out_phi_d   = out_phi_q;
    out_user_d  = out_user_q;
    if (out_ready) begin
      out_valid_d = theta_valid;
      out_user_d  = theta_user_tag;
      // wrap_A: the low A bits of the rounded phi.
      out_phi_d   = phi_rounded[AngleBits-1:0];
      if (theta_rounded[AngleBits+1]) begin
        out_theta_d = '0;
      end else if (theta_rounded > HalfCircle) begin
        out_theta_d = HalfCircle[AngleBits-1:0];
      end else begin
        out_theta_d = theta_rounded[AngleBits-1:0];
      end
    end
  end

  logic unused_phi_turn;
  assign unused_phi_turn = phi_rounded[AngleBits];

  // ---------------------------------------------------------------- registers
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      align_valid_q <= 1'b0;
      scale_valid_q <= 1'b0;
      out_valid_q   <= 1'b0;
    end else begin
      align_valid_q <= align_valid_d;
      scale_valid_q <= scale_valid_d;
      out_valid_q   <= out_valid_d;
    end
  end

  // Data registers need no reset: nothing reads them while their valid is low.
  always_ff @(posedge clk_i) begin
    align_x_q     <= align_x_d;
    align_y_q     <= align_y_d;
    align_z_q     <= align_z_d;
    align_phi_q   <= align_phi_d;
    align_zero_q  <= align_zero_d;
    align_user_q  <= align_user_d;
    scale_x_q     <= scale_x_d;
    scale_y_q     <= scale_y_d;
    scale_theta_q <= scale_theta_d;
    scale_zero_q  <= scale_zero_d;
    scale_phi_q   <= scale_phi_d;
    scale_user_q  <= scale_user_d;
    out_theta_q   <= out_theta_d;
    out_phi_q     <= out_phi_d;
    out_user_q    <= out_user_d;
  end

  assign valid_o = out_valid_q;
  assign theta_o = out_theta_q;
  assign phi_o   = out_phi_q;
  assign user_o  = out_user_q;

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({x_i, y_i, z_i, user_i})),
    .OutWidth($bits({theta_o, phi_o, user_o})),
    .Limit   (Latency),
    .Unit    ("bm_a1_to_angles"),
    .Items   ("vectors")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({x_i, y_i, z_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({theta_o, phi_o, user_o})
  );

  assert property (@(posedge clk_i) disable iff (!rst_ni)
      valid_o |-> theta_o <= HalfCircle[AngleBits-1:0])
    else $error("bm_a1_to_angles: theta beyond pi");
`endif

endmodule
