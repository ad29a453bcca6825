// A3, shade (DATAPATH.md section 6: `angular_dot`, `specular_power`, `shade`):
// n'.l and n'.h from three quarter-wave cosine lookups each, the specular
// power from the power table with linear interpolation, and the output code.
//
// Pipeline (Latency = 5 cycles, one fragment per cycle):
//   1 lookup   the six angle sums and differences (modulo 2^A) address six
//              cosine ROMs (the six instances of the table-bytes figure);
//              the ambient weight is aligned to S fraction bits
//   2 combine  t = (2^E + c_d) c_- + (2^E - c_d) c_+ for l and for h (exact)
//   3 narrow   dot = sat(round(t, 2E + 1 - S)) for l and h; D = max(0, n'.l);
//              x = clamp(n'.h, 0, 1) addresses the power table at k and k + 1
//              (one ROM with two read ports)
//   4 power    power = spec[k] + round((spec[k+1] - spec[k]) f, L); the
//              specular term align(w power, Q + Es - 1 -> S); I = ambient +
//              D + specular (u3.S, exact)
//   5 output   code = sat(round(I (2^B - 1), S)), I (2^B - 1) = (I << B) - I
//
// Bit-exact details that follow the C++ datapath:
// - The interpolation needs no f = 0 case: round(step * 0, L) = 0 in every
//   mode, and the second address is held at N when k = N.
// - A zero specular weight makes the specular term 0 by itself; dot_saturated_o
//   counts the n'.h saturation only when the weight is non-zero, because the
//   model skips that dot product then.
// - clipped_o: the intensity exceeded full scale (code saturated).
// ExposeTerms = 1 also delivers n'.l, n'.h and the power with every result,
// so the regression can compare them with `angular_dot` and `specular_power`;
// at 0 those ports are tied to zero and synthesis removes their registers.
//
// Handshake: valid/ready as in bm_cordic_vectoring; the whole pipeline
// advances when its output register is empty or being taken:
//   ready_o = ready_i | ~valid_o.
module bm_a3_shade #(
  parameter int unsigned AngleBits      = bm_pkg::DefaultAngleBits,
  parameter int unsigned CosAddrBits    = bm_pkg::DefaultCosAddrBits,
  parameter int unsigned CosEntryBits   = bm_pkg::DefaultCosEntryBits,
  parameter int unsigned ShadeFracBits  = bm_pkg::DefaultShadeFracBits,
  parameter int unsigned ShadeRounding  = bm_pkg::DefaultShadeRounding,
  parameter int unsigned SpecAddrBits   = bm_pkg::DefaultSpecAddrBits,
  parameter int unsigned SpecEntryBits  = bm_pkg::DefaultSpecEntryBits,
  parameter int unsigned OutputBits     = bm_pkg::DefaultOutputBits,
  parameter int unsigned OutputRounding = bm_pkg::DefaultOutputRounding,
  parameter int unsigned CoefFracBits   = bm_pkg::DefaultCoefFracBits,
  parameter int unsigned UserWidth      = 1,
  parameter bit          ExposeTerms    = 1'b0,
  parameter              CosFile        = "bm_cos.memh",
  parameter              SpecFile       = "bm_spec.memh"
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          valid_i,
  output logic                          ready_o,
  input  logic        [AngleBits-1:0]   normal_theta_i,  // A-bit binary angles
  input  logic        [AngleBits-1:0]   normal_phi_i,
  input  logic        [AngleBits-1:0]   light_theta_i,
  input  logic        [AngleBits-1:0]   light_phi_i,
  input  logic        [AngleBits-1:0]   half_theta_i,
  input  logic        [AngleBits-1:0]   half_phi_i,
  input  logic        [CoefFracBits:0]  ambient_i,       // u1.Q
  input  logic        [CoefFracBits:0]  specular_i,      // u1.Q
  input  logic        [UserWidth-1:0]   user_i,
  output logic                          valid_o,
  input  logic                          ready_i,
  output logic        [OutputBits-1:0]  code_o,
  output logic                          dot_saturated_o,
  output logic                          clipped_o,
  output logic signed [ShadeFracBits+1:0] dot_l_o,       // s2.S, ExposeTerms only
  output logic signed [ShadeFracBits+1:0] dot_h_o,       // s2.S, ExposeTerms only
  output logic        [SpecEntryBits-1:0] power_o,       // u1.(Es-1), ExposeTerms only
  output logic        [UserWidth-1:0]   user_o
);

  localparam int unsigned Latency = bm_pkg::A3Latency;

  localparam int unsigned E  = CosEntryBits;
  localparam int unsigned S  = ShadeFracBits;
  localparam int unsigned Q  = CoefFracBits;
  localparam int unsigned Es = SpecEntryBits;
  localparam int unsigned B  = OutputBits;

  localparam int unsigned TwiceWidth   = 2 * E + 4;  // t, 2E fraction bits
  localparam int unsigned DotWidth     = S + 2;      // s2.S
  // round(t, 2E + 1 - S) has S + 4 bits; an exact left shift (S > 2E + 1) S + 3.
  localparam int unsigned NarrowWidth  = S + 4;
  localparam int unsigned SpecFrac     = S - SpecAddrBits;  // L
  localparam int unsigned SpecEntries  = (1 << SpecAddrBits) + 1;
  // Ambient and specular terms lie in [0, 2]: S + 1 magnitude bits, a carry
  // from rounding, and a sign for the signed helpers.
  localparam int unsigned TermWidth      = S + 3;
  localparam int unsigned IntensityWidth = S + 3;  // u3.S: below 6
  localparam int unsigned CodeWideWidth  = IntensityWidth + B + 1;  // signed I (2^B - 1)

  localparam logic signed [E+1:0]       OneE     = (E + 2)'(1) <<< E;
  localparam logic signed [S+1:0]       OneDot   = (S + 2)'(1) <<< S;  // 1.0 in s2.S
  localparam logic [SpecAddrBits:0]     LastKnot = (SpecAddrBits + 1)'(1) << SpecAddrBits;
  localparam logic signed [B+4:0]       MaxCode  = (B + 5)'((1 << B) - 1);

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  // ---------------------------------------------------------------- 1 lookup
  // Angle sums and differences wrap modulo 2^A: A-bit arithmetic.
  logic [AngleBits-1:0] angle_l_dphi, angle_l_minus, angle_l_plus;
  logic [AngleBits-1:0] angle_h_dphi, angle_h_minus, angle_h_plus;
  assign angle_l_dphi  = normal_phi_i - light_phi_i;
  assign angle_l_minus = normal_theta_i - light_theta_i;
  assign angle_l_plus  = normal_theta_i + light_theta_i;
  assign angle_h_dphi  = normal_phi_i - half_phi_i;
  assign angle_h_minus = normal_theta_i - half_theta_i;
  assign angle_h_plus  = normal_theta_i + half_theta_i;

  logic signed [E:0] cos_l_dphi, cos_l_minus, cos_l_plus;
  logic signed [E:0] cos_h_dphi, cos_h_minus, cos_h_plus;

  bm_cos_lookup #(
    .AngleBits   (AngleBits),
    .CosAddrBits (CosAddrBits),
    .CosEntryBits(CosEntryBits),
    .CosFile     (CosFile)
  ) u_cos_l_dphi (
    .clk_i  (clk_i),
    .en_i   (advance),
    .angle_i(angle_l_dphi),
    .cos_o  (cos_l_dphi)
  );

  bm_cos_lookup #(
    .AngleBits   (AngleBits),
    .CosAddrBits (CosAddrBits),
    .CosEntryBits(CosEntryBits),
    .CosFile     (CosFile)
  ) u_cos_l_minus (
    .clk_i  (clk_i),
    .en_i   (advance),
    .angle_i(angle_l_minus),
    .cos_o  (cos_l_minus)
  );

  bm_cos_lookup #(
    .AngleBits   (AngleBits),
    .CosAddrBits (CosAddrBits),
    .CosEntryBits(CosEntryBits),
    .CosFile     (CosFile)
  ) u_cos_l_plus (
    .clk_i  (clk_i),
    .en_i   (advance),
    .angle_i(angle_l_plus),
    .cos_o  (cos_l_plus)
  );

  bm_cos_lookup #(
    .AngleBits   (AngleBits),
    .CosAddrBits (CosAddrBits),
    .CosEntryBits(CosEntryBits),
    .CosFile     (CosFile)
  ) u_cos_h_dphi (
    .clk_i  (clk_i),
    .en_i   (advance),
    .angle_i(angle_h_dphi),
    .cos_o  (cos_h_dphi)
  );

  bm_cos_lookup #(
    .AngleBits   (AngleBits),
    .CosAddrBits (CosAddrBits),
    .CosEntryBits(CosEntryBits),
    .CosFile     (CosFile)
  ) u_cos_h_minus (
    .clk_i  (clk_i),
    .en_i   (advance),
    .angle_i(angle_h_minus),
    .cos_o  (cos_h_minus)
  );

  bm_cos_lookup #(
    .AngleBits   (AngleBits),
    .CosAddrBits (CosAddrBits),
    .CosEntryBits(CosEntryBits),
    .CosFile     (CosFile)
  ) u_cos_h_plus (
    .clk_i  (clk_i),
    .en_i   (advance),
    .angle_i(angle_h_plus),
    .cos_o  (cos_h_plus)
  );

  logic signed [TermWidth-1:0] ambient_aligned;
  bm_align #(
    .InWidth (Q + 2),
    .FromFrac(Q),
    .ToFrac  (S),
    .Mode    (ShadeRounding),
    .OutWidth(TermWidth)
  ) u_align_ambient (
    .value_i({1'b0, ambient_i}),
    .value_o(ambient_aligned)
  );

  logic                        valid_d, valid_q;  // stage 1
  logic signed [TermWidth-1:0] ambient_d, ambient_q;
  logic        [Q:0]           weight_d, weight_q;
  logic        [UserWidth-1:0] user_d, user_q;

  // ---------------------------------------------------------------- 2 combine
  logic signed [E+1:0]          one_plus_l, one_minus_l, one_plus_h, one_minus_h;
  logic signed [TwiceWidth-1:0] twice_l, twice_h;
  // 2^E + c_d and 2^E - c_d lie in [1, 2^(E+1) - 1]. Each product needs
  // 2E + 3 bits; it is formed at the width of the sum, where it is exact.
  assign one_plus_l  = OneE + (E + 2)'(cos_l_dphi);
  assign one_minus_l = OneE - (E + 2)'(cos_l_dphi);
  assign one_plus_h  = OneE + (E + 2)'(cos_h_dphi);
  assign one_minus_h = OneE - (E + 2)'(cos_h_dphi);
  assign twice_l = TwiceWidth'(one_plus_l) * TwiceWidth'(cos_l_minus)
                 + TwiceWidth'(one_minus_l) * TwiceWidth'(cos_l_plus);
  assign twice_h = TwiceWidth'(one_plus_h) * TwiceWidth'(cos_h_minus)
                 + TwiceWidth'(one_minus_h) * TwiceWidth'(cos_h_plus);

  logic                         valid_q2_d, valid_q2;
  logic signed [TwiceWidth-1:0] twice_l_d, twice_l_q, twice_h_d, twice_h_q;
  logic signed [TermWidth-1:0]  ambient_q2_d, ambient_q2;
  logic        [Q:0]            weight_q2_d, weight_q2;
  logic        [UserWidth-1:0]  user_q2_d, user_q2;

  // ---------------------------------------------------------------- 3 narrow
  logic signed [NarrowWidth-1:0] narrow_l, narrow_h;

  bm_align #(
    .InWidth (TwiceWidth),
    .FromFrac(2 * E + 1),  // t / 2 = n'.v: the halving folds into the shift
    .ToFrac  (S),
    .Mode    (ShadeRounding),
    .OutWidth(NarrowWidth)
  ) u_narrow_l (
    .value_i(twice_l_q),
    .value_o(narrow_l)
  );

  bm_align #(
    .InWidth (TwiceWidth),
    .FromFrac(2 * E + 1),
    .ToFrac  (S),
    .Mode    (ShadeRounding),
    .OutWidth(NarrowWidth)
  ) u_narrow_h (
    .value_i(twice_h_q),
    .value_o(narrow_h)
  );

  logic signed [DotWidth-1:0] dot_l, dot_h;
  logic                       saturated_l, saturated_h;

  bm_saturate #(
    .InWidth (NarrowWidth),
    .OutWidth(DotWidth)
  ) u_saturate_l (
    .value_i    (narrow_l),
    .value_o    (dot_l),
    .saturated_o(saturated_l)
  );

  bm_saturate #(
    .InWidth (NarrowWidth),
    .OutWidth(DotWidth)
  ) u_saturate_h (
    .value_i    (narrow_h),
    .value_o    (dot_h),
    .saturated_o(saturated_h)
  );

  // Power-table address: x = clamp(n'.h, 0, 1) in u1.S, k = x >> L.
  logic [S:0]            spec_x;
  logic [SpecAddrBits:0] knot, next_knot;
  always_comb begin
    if (dot_h[DotWidth-1]) begin
      spec_x = '0;
    end else if (dot_h > OneDot) begin
      spec_x = OneDot[S:0];
    end else begin
      spec_x = dot_h[S:0];
    end
  end
  assign knot      = spec_x[S -: SpecAddrBits + 1];
  // At k = N the fraction is zero; holding the address at N keeps the second
  // read inside the table.
  assign next_knot = (knot == LastKnot) ? knot : knot + 1'b1;

  logic [Es-1:0] spec_rom [0:SpecEntries-1];
  initial begin
    $readmemh(SpecFile, spec_rom);
  end

  logic                          valid_q3_d, valid_q3;
  logic signed [DotWidth-1:0]    diffuse_d, diffuse_q;  // D = max(0, n'.l)
  logic signed [TermWidth-1:0]   ambient_q3_d, ambient_q3;
  logic        [Q:0]             weight_q3_d, weight_q3;
  logic                          dot_saturated_q3_d, dot_saturated_q3;
  logic        [UserWidth-1:0]   user_q3_d, user_q3;
  logic        [Es-1:0]          spec_lo_d, spec_lo_q, spec_hi_d, spec_hi_q;

  // ---------------------------------------------------------------- 4 power
  localparam int unsigned PowerWidth = Es + 2;  // signed, holds spec[k] + interpolation
  logic signed [PowerWidth-1:0] power_wide;
  logic        [Es-1:0]         power;

  if (SpecFrac == 0) begin : g_no_interpolation
    // Every x is a knot.
    assign power_wide = PowerWidth'($signed({1'b0, spec_lo_q}));
    logic unused_spec_hi;
    assign unused_spec_hi = ^spec_hi_q;
  end else begin : g_interpolation
    logic [SpecFrac-1:0] frac_d, frac_q;
    assign frac_d = advance ? spec_x[SpecFrac-1:0] : frac_q;
    always_ff @(posedge clk_i) begin
      frac_q <= frac_d;
    end
    localparam int unsigned StepWidth = Es + 1;
    localparam int unsigned StepProductWidth = StepWidth + SpecFrac + 1;
    logic signed [StepWidth-1:0]        step;
    logic signed [StepProductWidth-1:0] step_times_frac;
    logic signed [PowerWidth-1:0]       interpolated;
    assign step = $signed({1'b0, spec_hi_q}) - $signed({1'b0, spec_lo_q});
    assign step_times_frac = StepProductWidth'(step) * StepProductWidth'($signed({1'b0, frac_q}));
    bm_align #(
      .InWidth (StepProductWidth),
      .FromFrac(SpecFrac),
      .ToFrac  (0),
      .Mode    (ShadeRounding),
      .OutWidth(PowerWidth)
    ) u_round_step (
      .value_i(step_times_frac),
      .value_o(interpolated)
    );
    assign power_wide = PowerWidth'($signed({1'b0, spec_lo_q})) + interpolated;
  end
  // Between two entries of Es bits, so the top bits are zero.
  assign power = power_wide[Es-1:0];
  logic unused_power_top;
  assign unused_power_top = ^power_wide[PowerWidth-1:Es];

  localparam int unsigned WeightedWidth = Q + 1 + Es + 1;  // signed w power
  logic signed [WeightedWidth-1:0] weighted_power;
  logic signed [TermWidth-1:0]     specular_term;
  assign weighted_power = WeightedWidth'($signed({1'b0, weight_q3}))
                        * WeightedWidth'($signed({1'b0, power}));

  bm_align #(
    .InWidth (WeightedWidth),
    .FromFrac(Q + Es - 1),
    .ToFrac  (S),
    .Mode    (ShadeRounding),
    .OutWidth(TermWidth)
  ) u_align_specular (
    .value_i(weighted_power),
    .value_o(specular_term)
  );

  logic [IntensityWidth-1:0] intensity;
  assign intensity = IntensityWidth'(ambient_q3) + IntensityWidth'(diffuse_q)
                   + IntensityWidth'(specular_term);

  logic                      valid_q4_d, valid_q4;
  logic [IntensityWidth-1:0] intensity_d, intensity_q;
  logic                      dot_saturated_q4_d, dot_saturated_q4;
  logic [UserWidth-1:0]      user_q4_d, user_q4;

  // ---------------------------------------------------------------- 5 output
  logic signed [CodeWideWidth-1:0] code_scaled;  // I (2^B - 1), S fraction bits
  logic signed [B+4:0]             code_rounded;
  assign code_scaled = $signed({1'b0, intensity_q, {B{1'b0}}})
                     - CodeWideWidth'($signed({1'b0, intensity_q}));

  bm_round #(
    .InWidth(CodeWideWidth),
    .Shift  (S),
    .Mode   (OutputRounding)
  ) u_round_code (
    .value_i(code_scaled),
    .value_o(code_rounded)
  );

  logic            valid_q5_d, valid_q5;
  logic [B-1:0]    code_d, code_q;
  logic            clipped_d, clipped_q;
  logic            dot_saturated_q5_d, dot_saturated_q5;
  logic [UserWidth-1:0] user_q5_d, user_q5;

  // ---------------------------------------------------------------- next state
  always_comb begin
    valid_d            = valid_q;
    ambient_d          = ambient_q;
    weight_d           = weight_q;
    user_d             = user_q;
    valid_q2_d         = valid_q2;
    twice_l_d          = twice_l_q;
    twice_h_d          = twice_h_q;
    ambient_q2_d       = ambient_q2;
    weight_q2_d        = weight_q2;
    user_q2_d          = user_q2;
    valid_q3_d         = valid_q3;
    diffuse_d          = diffuse_q;
    ambient_q3_d       = ambient_q3;
    weight_q3_d        = weight_q3;
    dot_saturated_q3_d = dot_saturated_q3;
    user_q3_d          = user_q3;
    spec_lo_d          = spec_lo_q;
    spec_hi_d          = spec_hi_q;
    valid_q4_d         = valid_q4;
    intensity_d        = intensity_q;
    dot_saturated_q4_d = dot_saturated_q4;
    user_q4_d          = user_q4;
    valid_q5_d         = valid_q5;
    code_d             = code_q;
    clipped_d          = clipped_q;
    dot_saturated_q5_d = dot_saturated_q5;
    user_q5_d          = user_q5;
    if (advance) begin
      // 1
      valid_d   = valid_i;
      ambient_d = ambient_aligned;
      weight_d  = specular_i;
      user_d    = user_i;
      // 2
      valid_q2_d   = valid_q;
      twice_l_d    = twice_l;
      twice_h_d    = twice_h;
      ambient_q2_d = ambient_q;
      weight_q2_d  = weight_q;
      user_q2_d    = user_q;
      // 3
      valid_q3_d         = valid_q2;
      diffuse_d          = dot_l[DotWidth-1] ? '0 : dot_l;
      ambient_q3_d       = ambient_q2;
      weight_q3_d        = weight_q2;
      dot_saturated_q3_d = saturated_l | (saturated_h & (weight_q2 != '0));
      user_q3_d          = user_q2;
      spec_lo_d          = spec_rom[knot];
      spec_hi_d          = spec_rom[next_knot];
      // 4
      valid_q4_d         = valid_q3;
      intensity_d        = intensity;
      dot_saturated_q4_d = dot_saturated_q3;
      user_q4_d          = user_q3;
      // 5
      valid_q5_d         = valid_q4;
      dot_saturated_q5_d = dot_saturated_q4;
      user_q5_d          = user_q4;
      clipped_d          = 1'b0;
      if (code_rounded[B+4]) begin
        code_d    = '0;
        clipped_d = 1'b1;
      end else if (code_rounded > MaxCode) begin
        code_d    = '1;
        clipped_d = 1'b1;
      end else begin
        code_d = code_rounded[B-1:0];
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q  <= 1'b0;
      valid_q2 <= 1'b0;
      valid_q3 <= 1'b0;
      valid_q4 <= 1'b0;
      valid_q5 <= 1'b0;
    end else begin
      valid_q  <= valid_d;
      valid_q2 <= valid_q2_d;
      valid_q3 <= valid_q3_d;
      valid_q4 <= valid_q4_d;
      valid_q5 <= valid_q5_d;
    end
  end

  // Data registers need no reset: nothing reads them while their valid is low.
  always_ff @(posedge clk_i) begin
    ambient_q        <= ambient_d;
    weight_q         <= weight_d;
    user_q           <= user_d;
    twice_l_q        <= twice_l_d;
    twice_h_q        <= twice_h_d;
    ambient_q2       <= ambient_q2_d;
    weight_q2        <= weight_q2_d;
    user_q2          <= user_q2_d;
    diffuse_q        <= diffuse_d;
    ambient_q3       <= ambient_q3_d;
    weight_q3        <= weight_q3_d;
    dot_saturated_q3 <= dot_saturated_q3_d;
    user_q3          <= user_q3_d;
    spec_lo_q        <= spec_lo_d;
    spec_hi_q        <= spec_hi_d;
    intensity_q      <= intensity_d;
    dot_saturated_q4 <= dot_saturated_q4_d;
    user_q4          <= user_q4_d;
    code_q           <= code_d;
    clipped_q        <= clipped_d;
    dot_saturated_q5 <= dot_saturated_q5_d;
    user_q5          <= user_q5_d;
  end

  assign valid_o         = valid_q5;
  assign code_o          = code_q;
  assign clipped_o       = clipped_q;
  assign dot_saturated_o = dot_saturated_q5;
  assign user_o          = user_q5;

  // ---------------------------------------------------------------- exposed terms
  if (ExposeTerms) begin : g_expose
    logic signed [DotWidth-1:0] dot_l_q3, dot_l_q4, dot_l_q5, dot_h_q3, dot_h_q4, dot_h_q5;
    logic signed [DotWidth-1:0] dot_l_q3_d, dot_l_q4_d, dot_l_q5_d;
    logic signed [DotWidth-1:0] dot_h_q3_d, dot_h_q4_d, dot_h_q5_d;
    logic        [Es-1:0]       power_q4, power_q5, power_q4_d, power_q5_d;
    always_comb begin
      dot_l_q3_d = dot_l_q3;
      dot_l_q4_d = dot_l_q4;
      dot_l_q5_d = dot_l_q5;
      dot_h_q3_d = dot_h_q3;
      dot_h_q4_d = dot_h_q4;
      dot_h_q5_d = dot_h_q5;
      power_q4_d = power_q4;
      power_q5_d = power_q5;
      if (advance) begin
        dot_l_q3_d = dot_l;
        dot_l_q4_d = dot_l_q3;
        dot_l_q5_d = dot_l_q4;
        dot_h_q3_d = dot_h;
        dot_h_q4_d = dot_h_q3;
        dot_h_q5_d = dot_h_q4;
        // The power is computed from stage 3's registers, like the
        // intensity that stage 4 registers with it.
        power_q4_d = power;
        power_q5_d = power_q4;
      end
    end
    always_ff @(posedge clk_i) begin
      dot_l_q3 <= dot_l_q3_d;
      dot_l_q4 <= dot_l_q4_d;
      dot_l_q5 <= dot_l_q5_d;
      dot_h_q3 <= dot_h_q3_d;
      dot_h_q4 <= dot_h_q4_d;
      dot_h_q5 <= dot_h_q5_d;
      power_q4 <= power_q4_d;
      power_q5 <= power_q5_d;
    end
    assign dot_l_o = dot_l_q5;
    assign dot_h_o = dot_h_q5;
    assign power_o = power_q5;
  end else begin : g_hide
    assign dot_l_o = '0;
    assign dot_h_o = '0;
    assign power_o = '0;
  end

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({normal_theta_i, normal_phi_i, light_theta_i, light_phi_i, half_theta_i,
                     half_phi_i, ambient_i, specular_i, user_i})),
    .OutWidth($bits({code_o, dot_saturated_o, clipped_o, dot_l_o, dot_h_o, power_o, user_o})),
    .Limit   (Latency),
    .Unit    ("bm_a3_shade"),
    .Items   ("fragments")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({normal_theta_i, normal_phi_i, light_theta_i, light_phi_i, half_theta_i,
                  half_phi_i, ambient_i, specular_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({code_o, dot_saturated_o, clipped_o, dot_l_o, dot_h_o, power_o, user_o})
  );
`endif

endmodule
