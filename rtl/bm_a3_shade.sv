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
//              x = clamp(n'.h, 0, 1) addresses the power table of the
//              fragment's copy at k and k + 1 (one RAM with two read ports)
//   4 power    power = spec[k] + round((spec[k+1] - spec[k]) f, L); the
//              specular term align(w power, Q + Es - 1 -> S); I = ambient +
//              D + specular (u3.S, exact)
//   5 output   code = sat(round(I (2^B - 1), S)), I (2^B - 1) = (I << B) - I
//
// Structure: two generate loops over the vectors (v = 0: l, 1: h) hold the
// dot products, g_lookup[v] stage 1 with its three lookups in g_term[t] (t =
// 0: phi_n - phi_v, 1: theta_n - theta_v, 2: theta_n + theta_v) and g_dot[v]
// stages 2 and 3. What later stages need beside the datapath (valid bits,
// user tag, the weights, the saturation flag) rides in bm_pipe_reg shift
// registers that advance with it; only the valid bits are reset.
//
// Programmable state (bm_state, the pipe's configuration port). With
// TableWritePort = 1 (as bm_pipe builds it) the power table is StateBuffers
// RAMs (copies), each of N = 2^SpecAddrBits + 1 entries; copy_i names the
// fragment's copy, whose table stage 3 reads, and the material (ambient_i,
// specular_i) is that copy's, chosen by the caller. The write port stores
// entries windex_i .. windex_i + wcount_i - 1 of copy wcopy_i (entry j from
// wdata_i[j Es +: Es], up to TableWriteRate a cycle) at the clock edge; a read
// in the same cycle sees the old entry. The caller writes a copy only while
// no fragment of that copy is between the accept and the read,
// bm_pkg::StateReadOffset cycles after it without a stall. Copy 0 starts with
// SpecFile's content and the others undefined, so with the write port idle
// (we_i low) and copy_i 0 the unit is the fixed-table A3. With
// TableWritePort = 0 (the default) the table is SpecFile's ROM and the write
// port and copy_i are ignored: the unit's stand-alone build, whose test
// drives neither (their undriven inputs start random).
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
  // The power table: 1, StateBuffers RAMs behind the write port (the pipe);
  // 0, one ROM of SpecFile, the write port and copy_i ignored (the unit on
  // its own, whose inputs nobody else drives).
  parameter bit          TableWritePort = 1'b0,
  parameter int unsigned StateBuffers   = bm_pkg::DefaultStateBuffers,    // table copies, 1 or 2
  parameter int unsigned TableWriteRate = bm_pkg::DefaultTableWriteRate,  // entries per write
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
  input  logic                          copy_i,          // the fragment's state copy
  input  logic        [UserWidth-1:0]   user_i,
  output logic                          valid_o,
  input  logic                          ready_i,
  output logic        [OutputBits-1:0]  code_o,
  output logic                          dot_saturated_o,
  output logic                          clipped_o,
  output logic signed [ShadeFracBits+1:0] dot_l_o,       // s2.S, ExposeTerms only
  output logic signed [ShadeFracBits+1:0] dot_h_o,       // s2.S, ExposeTerms only
  output logic        [SpecEntryBits-1:0] power_o,       // u1.(Es-1), ExposeTerms only
  output logic        [UserWidth-1:0]   user_o,
  // power-table write port
  input  logic                          we_i,
  input  logic                          wcopy_i,
  input  logic        [SpecAddrBits:0]  windex_i,        // the first entry written, k
  input  logic [TableWriteRate*SpecEntryBits-1:0] wdata_i,  // entry k + j at [j Es +: Es]
  input  logic [$clog2(TableWriteRate+1)-1:0]     wcount_i  // entries written, 1 .. TableWriteRate
);

  localparam int unsigned Latency = bm_pkg::A3Latency;
  // Stage 3 reads the power table: StateReadOffset cycles after the accept.
  localparam int unsigned TableReadOffset = 2;
  localparam int unsigned StateReadOffset = bm_pkg::StateReadOffset;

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

  localparam int unsigned Vectors  = 2;  // n'.v for v = VecL (l) and v = VecH (h)
  localparam int unsigned VecL     = 0;
  localparam int unsigned VecH     = 1;
  localparam int unsigned Terms    = 3;  // the cosines of one dot product
  localparam int unsigned CosWidth = E + 1;  // s1.E

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  // ---------------------------------------------------------------- valid, tag
  // Through all stages, in shift registers that advance with the datapath;
  // the valid bits are the only registers with a reset.
  bm_pipe_reg #(
    .Width (1),
    .Stages(Latency),
    .Reset (1'b1)
  ) u_valid (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (advance),
    .data_i(valid_i),
    .data_o(valid_o)
  );

  bm_pipe_reg #(
    .Width (UserWidth),
    .Stages(Latency)
  ) u_user (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (advance),
    .data_i(user_i),
    .data_o(user_o)
  );

  // ---------------------------------------------------------------- 1 lookup
  // Block g_lookup[v] reads vector v's three cosines (v = VecL: l, VecH: h),
  // g_term[t] the one of field t of its angles.
  logic [Vectors*Terms*CosWidth-1:0] cosines;  // cosine t of vector v at field Terms v + t, s1.E

  for (genvar v = 0; v < Vectors; v++) begin : g_lookup
    // Angle sums and differences wrap modulo 2^A: A-bit arithmetic.
    logic [AngleBits-1:0]       theta, phi;
    logic [Terms*AngleBits-1:0] angles;
    assign theta  = (v == VecL) ? light_theta_i : half_theta_i;
    assign phi    = (v == VecL) ? light_phi_i : half_phi_i;
    assign angles = {normal_theta_i + theta, normal_theta_i - theta, normal_phi_i - phi};

    for (genvar t = 0; t < Terms; t++) begin : g_term
      bm_cos_lookup #(
        .AngleBits   (AngleBits),
        .CosAddrBits (CosAddrBits),
        .CosEntryBits(CosEntryBits),
        .CosFile     (CosFile)
      ) u_cos (
        .clk_i  (clk_i),
        .en_i   (advance),
        .angle_i(angles[t*AngleBits +: AngleBits]),
        .cos_o  (cosines[(Terms*v+t)*CosWidth +: CosWidth])
      );
    end
  end

  // ---------------------------------------------------------------- 2 combine, 3 narrow
  // Block g_dot[v] combines vector v's cosines into t, registers it and
  // narrows it to the saturated n'.v. 2^E + c_d and 2^E - c_d lie in
  // [1, 2^(E+1) - 1]. Each product needs 2E + 3 bits; it is formed at the
  // width of the sum, where it is exact.
  logic [Vectors*DotWidth-1:0] dots;       // n'.v at field v, s2.S
  logic [Vectors-1:0]          saturated;  // the narrowing of n'.v saturated

  for (genvar v = 0; v < Vectors; v++) begin : g_dot
    logic signed [CosWidth-1:0]   cos_dphi, cos_minus, cos_plus;
    logic signed [E+1:0]          one_plus, one_minus;
    logic signed [TwiceWidth-1:0] twice, twice_d, twice_q;
    assign {cos_plus, cos_minus, cos_dphi} = cosines[Terms*v*CosWidth +: Terms*CosWidth];
    assign one_plus  = OneE + (E + 2)'(cos_dphi);
    assign one_minus = OneE - (E + 2)'(cos_dphi);
    assign twice = TwiceWidth'(one_plus) * TwiceWidth'(cos_minus)
                 + TwiceWidth'(one_minus) * TwiceWidth'(cos_plus);

    always_comb begin
      twice_d = twice_q;
      if (advance) begin
        twice_d = twice;
      end
    end

    always_ff @(posedge clk_i) begin
      twice_q <= twice_d;
    end

    logic signed [NarrowWidth-1:0] narrow;

    bm_align #(
      .InWidth (TwiceWidth),
      .FromFrac(2 * E + 1),  // t / 2 = n'.v: the halving folds into the shift
      .ToFrac  (S),
      .Mode    (ShadeRounding),
      .OutWidth(NarrowWidth)
    ) u_narrow (
      .value_i(twice_q),
      .value_o(narrow)
    );

    bm_saturate #(
      .InWidth (NarrowWidth),
      .OutWidth(DotWidth)
    ) u_saturate (
      .value_i    (narrow),
      .value_o    (dots[v*DotWidth +: DotWidth]),
      .saturated_o(saturated[v])
    );
  end

  // ---------------------------------------------------------------- 3 power address
  logic signed [DotWidth-1:0] dot_l, dot_h;
  assign dot_l = dots[VecL*DotWidth +: DotWidth];
  assign dot_h = dots[VecH*DotWidth +: DotWidth];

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

  // The power table, read at k and k + 1 for the fragment in stage 3.
  localparam int unsigned IndexWidth = SpecAddrBits + 1;
  localparam int unsigned RateWidth  = $clog2(TableWriteRate + 1);
  logic [Es-1:0] spec_lo, spec_hi;

  if (TableWritePort) begin : g_ram
    // Block g_table[b] holds copy b, a RAM with one write port per lane of
    // the write port and two read ports (k, k + 1).
    logic [TableWriteRate-1:0]            lane_we;     // entry windex_i + j is written
    logic [TableWriteRate*IndexWidth-1:0] lane_index;  // windex_i + j at field j
    for (genvar j = 0; j < TableWriteRate; j++) begin : g_lane
      assign lane_we[j] = we_i & (wcount_i > RateWidth'(j));
      assign lane_index[j*IndexWidth +: IndexWidth] = windex_i + IndexWidth'(j);
    end

    logic [StateBuffers*Es-1:0] table_lo, table_hi;  // copy b's entries k, k + 1 at field b
    for (genvar b = 0; b < StateBuffers; b++) begin : g_table
      logic          written;
      logic [Es-1:0] entries [0:SpecEntries-1];
      if (b == 0) begin : g_initial
        initial begin
          $readmemh(SpecFile, entries);
        end
      end
      assign written = StateBuffers == 1 || wcopy_i == 1'(b);
      // A RAM (prim_ram style): the enabled lanes store at the edge.
      always_ff @(posedge clk_i) begin
        for (int unsigned j = 0; j < TableWriteRate; j++) begin
          if (written && lane_we[j]) begin
            entries[lane_index[j*IndexWidth +: IndexWidth]] <= wdata_i[j*Es +: Es];
          end
        end
      end
      assign table_lo[b*Es +: Es] = entries[knot];
      assign table_hi[b*Es +: Es] = entries[next_knot];
    end

    // The fragment's copy, carried through stages 1 and 2 to the read.
    logic copy_q2;
    bm_pipe_reg #(
      .Width (1),
      .Stages(TableReadOffset)  // stages 1 and 2
    ) u_copy (
      .clk_i (clk_i),
      .rst_ni(rst_ni),
      .en_i  (advance),
      .data_i(copy_i),
      .data_o(copy_q2)
    );
    if (StateBuffers == 2) begin : g_select_copy
      assign spec_lo = copy_q2 ? table_lo[Es +: Es] : table_lo[0 +: Es];
      assign spec_hi = copy_q2 ? table_hi[Es +: Es] : table_hi[0 +: Es];
    end else begin : g_one_copy
      logic unused_copy;
      assign unused_copy = copy_q2 ^ wcopy_i;
      assign spec_lo     = table_lo;
      assign spec_hi     = table_hi;
    end
  end else begin : g_rom
    // SpecFile's table, fixed.
    logic [Es-1:0] spec_rom [0:SpecEntries-1];
    initial begin
      $readmemh(SpecFile, spec_rom);
    end
    assign spec_lo = spec_rom[knot];
    assign spec_hi = spec_rom[next_knot];
    logic unused_write_port;
    assign unused_write_port = ^{copy_i, we_i, wcopy_i, windex_i, wdata_i, wcount_i};
  end

  logic signed [DotWidth-1:0] diffuse_d, diffuse_q;  // D = max(0, n'.l)
  logic        [Es-1:0]       spec_lo_d, spec_lo_q, spec_hi_d, spec_hi_q;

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

  logic        [Q:0]           weight_q3;
  logic signed [TermWidth-1:0] ambient_q3;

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

  logic [IntensityWidth-1:0] intensity_d, intensity_q;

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

  logic [B-1:0] code_d, code_q;
  logic         clipped_d, clipped_q;

  // ---------------------------------------------------------------- next state
  always_comb begin
    diffuse_d   = diffuse_q;
    spec_lo_d   = spec_lo_q;
    spec_hi_d   = spec_hi_q;
    intensity_d = intensity_q;
    code_d      = code_q;
    clipped_d   = clipped_q;
    if (advance) begin
      // 3
      diffuse_d = dot_l[DotWidth-1] ? '0 : dot_l;
      spec_lo_d = spec_lo;
      spec_hi_d = spec_hi;
      // 4
      intensity_d = intensity;
      // 5
      clipped_d = 1'b0;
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

  // Data registers need no reset: nothing reads them while their valid is low.
  always_ff @(posedge clk_i) begin
    diffuse_q   <= diffuse_d;
    spec_lo_q   <= spec_lo_d;
    spec_hi_q   <= spec_hi_d;
    intensity_q <= intensity_d;
    code_q      <= code_d;
    clipped_q   <= clipped_d;
  end

  assign code_o    = code_q;
  assign clipped_o = clipped_q;

  // ---------------------------------------------------------------- side band
  // Shift registers that advance with the datapath carry what its stages need
  // later: the aligned ambient weight into stage 4's sum; the specular weight
  // into stage 3, whose saturation flag needs to know whether it is zero, and
  // on into stage 4's product; that flag from stage 3 to the output.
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

  bm_pipe_reg #(
    .Width (TermWidth),
    .Stages(3)  // stages 1 to 3
  ) u_ambient (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (advance),
    .data_i(ambient_aligned),
    .data_o(ambient_q3)
  );

  logic [Q:0] weight_q2;

  bm_pipe_reg #(
    .Width (Q + 1),
    .Stages(2)  // stages 1 and 2
  ) u_weight (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (advance),
    .data_i(specular_i),
    .data_o(weight_q2)
  );

  bm_pipe_reg #(
    .Width (Q + 1),
    .Stages(1)  // stage 3
  ) u_weight_q3 (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (advance),
    .data_i(weight_q2),
    .data_o(weight_q3)
  );

  logic dot_saturated;
  assign dot_saturated = saturated[VecL] | (saturated[VecH] & (weight_q2 != '0));

  bm_pipe_reg #(
    .Width (1),
    .Stages(3)  // stages 3 to 5
  ) u_dot_saturated (
    .clk_i (clk_i),
    .rst_ni(rst_ni),
    .en_i  (advance),
    .data_i(dot_saturated),
    .data_o(dot_saturated_o)
  );

  // ---------------------------------------------------------------- exposed terms
  if (ExposeTerms) begin : g_expose
    logic [Vectors*DotWidth-1:0] dots_q5;

    bm_pipe_reg #(
      .Width (Vectors * DotWidth),
      .Stages(3)  // stages 3 to 5
    ) u_dots (
      .clk_i (clk_i),
      .rst_ni(rst_ni),
      .en_i  (advance),
      .data_i(dots),
      .data_o(dots_q5)
    );

    // The power is computed from stage 3's registers, like the intensity
    // that stage 4 registers with it.
    bm_pipe_reg #(
      .Width (Es),
      .Stages(2)  // stages 4 and 5
    ) u_power (
      .clk_i (clk_i),
      .rst_ni(rst_ni),
      .en_i  (advance),
      .data_i(power),
      .data_o(power_o)
    );

    assign dot_l_o = dots_q5[VecL*DotWidth +: DotWidth];
    assign dot_h_o = dots_q5[VecH*DotWidth +: DotWidth];
  end else begin : g_hide
    assign dot_l_o = '0;
    assign dot_h_o = '0;
    assign power_o = '0;
  end

`ifndef SYNTHESIS
  // Every power-table read and write stays inside its 2^a + 1 entries (an
  // out-of-range read returns X in simulation and garbage in silicon, even
  // where its weight is zero).
  assert property (@(posedge clk_i) disable iff (!rst_ni) knot <= LastKnot && next_knot <= LastKnot)
    else $error("bm_a3_shade: power-table read at %0d or %0d beyond entry %0d", knot, next_knot,
                LastKnot);
  if (TableWritePort) begin : g_write_bounds
    for (genvar j = 0; j < TableWriteRate; j++) begin : g_lane_bound
      assert property (@(posedge clk_i) disable iff (!rst_ni)
          we_i && wcount_i > RateWidth'(j) |-> windex_i + IndexWidth'(j) <= LastKnot)
        else $error("bm_a3_shade: power-table write beyond entry %0d", LastKnot);
    end
  end
  bm_stream_checker #(
    .InWidth ($bits({normal_theta_i, normal_phi_i, light_theta_i, light_phi_i, half_theta_i,
                     half_phi_i, ambient_i, specular_i, copy_i, user_i})),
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
                  half_phi_i, ambient_i, specular_i, copy_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({code_o, dot_saturated_o, clipped_o, dot_l_o, dot_h_o, power_o, user_o})
  );

  initial begin
    if (TableWritePort && StateReadOffset != TableReadOffset) begin
      $fatal(1, "bm_a3_shade: reads the power table %0d cycles after the accept, not %0d",
             TableReadOffset, StateReadOffset);
    end
    if (StateBuffers != 1 && StateBuffers != 2) begin
      $fatal(1, "bm_a3_shade: StateBuffers is %0d, not 1 or 2", StateBuffers);
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      TableWritePort && we_i |-> wcount_i != '0 && wcount_i <= RateWidth'(TableWriteRate) &&
               32'(windex_i) + 32'(wcount_i) <= SpecEntries)
    else $error("bm_a3_shade: a table write past the table's %0d entries", SpecEntries);
`endif

endmodule
