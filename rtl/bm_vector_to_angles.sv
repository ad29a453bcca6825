// vector_to_angles (DATAPATH.md section 3) without registers: the filtering
// A2 converts its blend (section 5a) in the cycle the last texel is in its
// response register, so that the fragment is in A2's output on r[k]
// (TIMING.md section 4). The arithmetic is bm_a1_to_angles's, step for step:
//   align   x, y, z from BlendFracBits to C fraction bits (CordicRounding)
//   phi     half-turn pre-rotation of (x, y) when x < 0, n vectoring
//           iterations, rho = K |(x, y)|; phi_acc = 0 when (x, y) = 0
//   scale   X = round(z K, C), Y = rho; quarter-turn pre-rotation when X < 0
//   theta   n vectoring iterations; theta_acc = 0 when (X, Y) = 0
//   output  theta = clamp(round(theta_acc, G), 0, pi),
//           phi = wrap_A(round(phi_acc, G))
// with the same widths: C + 5 bits for x and y, A + G for the phi
// accumulator (held modulo a turn), A + G + 1 for theta's. The input must
// lie below 2 in magnitude per component, with |(x, y, z)| < 2 sqrt(3), as
// A1's; a blend of unit texels has |v| <= 1.
//
// Each iteration's atan[i] is a constant of the table file (AtanFile), and
// K_raw (GainFile) makes the multiplier a constant multiplier. Purely
// combinational: 2 CordicIterations adders deep on x and y.
module bm_vector_to_angles #(
  parameter int unsigned BlendBits        = 47,  // signed input components
  parameter int unsigned BlendFracBits    = 43,  // their fraction bits
  parameter int unsigned AngleBits        = bm_pkg::DefaultAngleBits,
  parameter int unsigned CordicIterations = bm_pkg::DefaultCordicIterations,
  parameter int unsigned CordicFracBits   = bm_pkg::DefaultCordicFracBits,
  parameter int unsigned CordicGuardBits  = bm_pkg::DefaultCordicGuardBits,
  parameter int unsigned CordicRounding   = bm_pkg::DefaultCordicRounding,
  parameter              AtanFile         = "bm_atan.memh",
  parameter              GainFile         = "bm_gain.memh"
) (
  input  logic signed [BlendBits-1:0]    x_i,
  input  logic signed [BlendBits-1:0]    y_i,
  input  logic signed [BlendBits-1:0]    z_i,
  output logic        [AngleBits-1:0] theta_o,  // unsigned, [0, 2^(A-1)] = [0, pi]
  output logic signed [AngleBits-1:0] phi_o     // binary angle, [-pi, pi)
);

  localparam int unsigned Width        = CordicFracBits + 5;
  localparam int unsigned AtanBits     = AngleBits + CordicGuardBits;
  localparam int unsigned PhiWidth     = AtanBits;
  localparam int unsigned ThetaWidth   = AtanBits + 1;
  localparam int unsigned GainBits     = CordicFracBits + 2;
  localparam int unsigned ProductWidth = Width + GainBits + 1;

  localparam logic signed [PhiWidth-1:0]   HalfTurn    = PhiWidth'(1) <<< (AtanBits - 1);
  localparam logic signed [ThetaWidth-1:0] QuarterTurn = ThetaWidth'(1) <<< (AtanBits - 2);
  localparam logic signed [AngleBits+1:0]  HalfCircle  = (AngleBits + 2)'(1) <<< (AngleBits - 1);

  logic [AtanBits-1:0] atan_rom [0:CordicIterations-1];
  logic [GainBits-1:0] gain_rom [0:0];
  initial begin
    $readmemh(AtanFile, atan_rom);
    $readmemh(GainFile, gain_rom);
  end

  // ---------------------------------------------------------------- align
  logic signed [Width-1:0] x_aligned, y_aligned, z_aligned;

  bm_align #(
    .InWidth (BlendBits),
    .FromFrac(BlendFracBits),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_x (
    .value_i(x_i),
    .value_o(x_aligned)
  );

  bm_align #(
    .InWidth (BlendBits),
    .FromFrac(BlendFracBits),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_y (
    .value_i(y_i),
    .value_o(y_aligned)
  );

  bm_align #(
    .InWidth (BlendBits),
    .FromFrac(BlendFracBits),
    .ToFrac  (CordicFracBits),
    .Mode    (CordicRounding),
    .OutWidth(Width)
  ) u_align_z (
    .value_i(z_i),
    .value_o(z_aligned)
  );

  // ---------------------------------------------------------------- phi
  logic                       xy_zero;
  logic signed [Width-1:0]    phi_x0, phi_y0;
  logic signed [PhiWidth-1:0] phi_start;
  assign xy_zero = (x_aligned == '0) && (y_aligned == '0);

  always_comb begin
    if (x_aligned[Width-1]) begin
      phi_x0    = -x_aligned;
      phi_y0    = -y_aligned;
      phi_start = HalfTurn;
    end else begin
      phi_x0    = x_aligned;
      phi_y0    = y_aligned;
      phi_start = '0;
    end
  end

  // Iteration i of each CORDIC, from the values before it; signals local to
  // each generate block, linked by name (Yosys 0.23 takes no packed 2-D
  // arrays).
  for (genvar i = 0; i < CordicIterations; i++) begin : g_phi
    logic signed [Width-1:0]    x_in, y_in, x_out, y_out;
    logic signed [PhiWidth-1:0] angle_in, angle_out;
    if (i == 0) begin : g_first
      assign x_in     = phi_x0;
      assign y_in     = phi_y0;
      assign angle_in = phi_start;
    end else begin : g_next
      assign x_in     = g_phi[i-1].x_out;
      assign y_in     = g_phi[i-1].y_out;
      assign angle_in = g_phi[i-1].angle_out;
    end
    logic signed [PhiWidth-1:0] atan_step;
    assign atan_step = PhiWidth'(atan_rom[i]);
    always_comb begin
      if (y_in[Width-1]) begin
        x_out     = x_in - (y_in >>> i);
        y_out     = y_in + (x_in >>> i);
        angle_out = angle_in - atan_step;
      end else begin
        x_out     = x_in + (y_in >>> i);
        y_out     = y_in - (x_in >>> i);
        angle_out = angle_in + atan_step;
      end
    end
  end

  logic signed [Width-1:0]    rho;
  logic signed [PhiWidth-1:0] phi_acc;
  assign rho     = xy_zero ? '0 : g_phi[CordicIterations-1].x_out;
  assign phi_acc = xy_zero ? '0 : g_phi[CordicIterations-1].angle_out;

  // ---------------------------------------------------------------- scale
  logic signed [ProductWidth-1:0] z_times_gain;
  logic signed [Width-1:0]        z_scaled;
  assign z_times_gain = z_aligned * $signed({1'b0, gain_rom[0]});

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

  logic                         xz_zero;
  logic signed [Width-1:0]      theta_x0, theta_y0;
  logic signed [ThetaWidth-1:0] theta_start;
  assign xz_zero = (z_scaled == '0) && (rho == '0);

  always_comb begin
    if (z_scaled[Width-1]) begin
      theta_x0    = rho;
      theta_y0    = -z_scaled;
      theta_start = QuarterTurn;
    end else begin
      theta_x0    = z_scaled;
      theta_y0    = rho;
      theta_start = '0;
    end
  end

  // ---------------------------------------------------------------- theta
  for (genvar i = 0; i < CordicIterations; i++) begin : g_theta
    logic signed [Width-1:0]      x_in, y_in, x_out, y_out;
    logic signed [ThetaWidth-1:0] angle_in, angle_out;
    if (i == 0) begin : g_first
      assign x_in     = theta_x0;
      assign y_in     = theta_y0;
      assign angle_in = theta_start;
    end else begin : g_next
      assign x_in     = g_theta[i-1].x_out;
      assign y_in     = g_theta[i-1].y_out;
      assign angle_in = g_theta[i-1].angle_out;
    end
    logic signed [ThetaWidth-1:0] atan_step;
    assign atan_step = ThetaWidth'(atan_rom[i]);
    always_comb begin
      if (y_in[Width-1]) begin
        x_out     = x_in - (y_in >>> i);
        y_out     = y_in + (x_in >>> i);
        angle_out = angle_in - atan_step;
      end else begin
        x_out     = x_in + (y_in >>> i);
        y_out     = y_in - (x_in >>> i);
        angle_out = angle_in + atan_step;
      end
    end
  end

  // The last iterations' x and y (K^2 |v| and the residual) are not needed.
  logic unused_theta_vector;
  assign unused_theta_vector = ^{g_theta[CordicIterations-1].x_out,
                                 g_theta[CordicIterations-1].y_out,
                                 g_phi[CordicIterations-1].y_out};

  // ---------------------------------------------------------------- output
  logic signed [ThetaWidth-1:0] theta_acc;
  logic signed [AngleBits+1:0]  theta_rounded;
  logic signed [AngleBits:0]    phi_rounded;
  assign theta_acc = xz_zero ? '0 : g_theta[CordicIterations-1].angle_out;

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
    .value_i(phi_acc),
    .value_o(phi_rounded)
  );

  always_comb begin
    if (theta_rounded[AngleBits+1]) begin
      theta_o = '0;
    end else if (theta_rounded > HalfCircle) begin
      theta_o = HalfCircle[AngleBits-1:0];
    end else begin
      theta_o = theta_rounded[AngleBits-1:0];
    end
  end

  // wrap_A: the low A bits of the rounded phi.
  assign phi_o = phi_rounded[AngleBits-1:0];
  logic unused_phi_turn;
  assign unused_phi_turn = phi_rounded[AngleBits];

endmodule
