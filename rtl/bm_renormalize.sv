// Renormalization after L2 (DATAPATH.md section 2, `renormalize`), vector
// domain, for one fragment per transfer: l' and h' scaled to unit length by a
// table 1/sqrt (light_unit.renormalize = table), optionally refined by one
// Newton-Raphson step (= newton, parameter Newton). Each vector has its own
// table ROM: the two instances of the table-bytes figure.
//
// Pipeline (Latency = 4 cycles for table, 7 for newton; one fragment per cycle):
//   1 square     q = x^2 + y^2 + z^2, exact, 2f fraction bits (f = I - 2),
//                2I bits: q <= 12
//   2 look up    m = q 4^s in [1/4, 1); the table address is m's top a bits
//                minus 2^(a-2); y = rsqrt[address] (a synchronous ROM read)
//   3-5 newton   y2 = round(y y, e); t = round(m_e y2, e), m_e = align(m, 2f ->
//                e); y = round(y (3 2^e - t), e + 1)                (Newton only)
//   L-1 scale    the exact products v y, f + e fraction bits
//   L narrow     v y 2^s aligned to f fraction bits (r_mode), sat to s2.f; a
//                zero vector (q = 0) passes unchanged and never saturates
// (I = InterpBits, a = RenormAddrBits, e = RenormEntryBits - 2, r_mode =
// RenormRounding.)
//
// Normalization without a division by two. With P the highest base-4 digit of
// q that is not zero (bits 2P + 1 and 2P), q has D = P + 1 base-4 digits, so
// DATAPATH's s = floor((2f - L) / 2) is f - D, in [-2, f - 1]. The unit shifts
// q left by 2 k, k = f + 1 - P = s + 2 >= 0, which puts that digit on top of
// the 2I-bit word: then m = n >> 4 (for s < 0 exactly the model's flooring
// right shift), and its top a bits are n's top a bits. The same k aligns the
// result: round(v y 2^s, e) = round((v y) << k, e + 2), one fixed rounding
// after an exact left shift instead of a variable-distance rounding.
//
// Widths cover any table entry of RenormEntryBits bits, not only the
// generator's (whose entries lie in (1, 2]): y2 <= 2^(e+4), t <= 2^(e+4),
// 3 2^e - t >= -13 2^e, and the refined y lies below 2^(e+5) in magnitude.
//
// Ports: component c of light_i, half_i, light_o and half_o is the field
// [c I +: I], s2.(I - 2), as bm_l2_interpolate's outputs. saturated_o: a
// component of l' or h' saturated (the model's renorm_saturated counts
// fragments). RsqrtFile is the generator's bm_rsqrt.memh for this set.
//
// Parameters: the widths and rounding default to bm_pkg's, which are the
// parameter set's (params.hpp: light_unit.interp_bits, renorm_addr_bits,
// renorm_entry_bits, renorm_rounding); other sets are passed with -G.
//
// Handshake: as bm_a3_shade. The whole pipeline advances when its output
// register is empty or being taken: ready_o = ready_i | ~valid_o.
module bm_renormalize #(
  parameter int unsigned InterpBits      = bm_pkg::DefaultInterpBits,
  parameter int unsigned RenormAddrBits  = bm_pkg::DefaultRenormAddrBits,
  parameter int unsigned RenormEntryBits = bm_pkg::DefaultRenormEntryBits,
  parameter int unsigned RenormRounding  = bm_pkg::DefaultRenormRounding,
  parameter bit          Newton          = 1'b0,  // light_unit.renormalize: table (0), newton (1)
  parameter int unsigned UserWidth       = 1,
  parameter              RsqrtFile       = "bm_rsqrt.memh"
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      valid_i,
  output logic                      ready_o,
  input  logic [3*InterpBits-1:0]   light_i,
  input  logic [3*InterpBits-1:0]   half_i,
  input  logic [UserWidth-1:0]      user_i,
  output logic                      valid_o,
  input  logic                      ready_i,
  output logic [3*InterpBits-1:0]   light_o,
  output logic [3*InterpBits-1:0]   half_o,
  output logic                      saturated_o,
  output logic [UserWidth-1:0]      user_o
);

  localparam int unsigned I       = InterpBits;
  localparam int unsigned F       = I - 2;
  localparam int unsigned A       = RenormAddrBits;
  localparam int unsigned Er      = RenormEntryBits;
  localparam int unsigned E       = Er - 2;
  localparam int unsigned Latency = Newton ? bm_pkg::RenormNewtonLatency
                                           : bm_pkg::RenormTableLatency;

  localparam int unsigned Entries   = 3 * (1 << (A - 2));
  localparam int unsigned QWidth    = 2 * I;            // u4.2f
  localparam int unsigned ShiftBits = $clog2(F + 2);    // k in [0, f + 1]
  // What the refinement stages carry along for the last two: v, k, q = 0.
  localparam int unsigned CarryWidth = 3 * I + ShiftBits + 1;
  // y as a signed operand of the scale stage: u2.e from the table, or the
  // refined value.
  localparam int unsigned YWidth    = Newton ? E + 7 : E + 3;
  localparam int unsigned ProdWidth = I + YWidth;
  localparam int unsigned WideWidth = ProdWidth + F + 1;       // (v y) << k
  localparam int unsigned RoundWidth = WideWidth - (E + 2) + 1;

  localparam logic [A-1:0] AddrBias = A'(1) << (A - 2);

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  // valid and user of stage k + 1 are bit k and field k of these.
  logic [Latency-1:0]           valid_d, valid_q;
  logic [Latency*UserWidth-1:0] user_d, user_q;

  logic [1:0] vector_saturated;

  for (genvar j = 0; j < 2; j++) begin : g_vector
    logic [3*I-1:0] v_in;
    if (j == 0) begin : g_l
      assign v_in = light_i;
    end else begin : g_h
      assign v_in = half_i;
    end

    // ------------------------------------------------------------ 1 square
    // Each square is at most 2^(2I-2) (at -2), so it is non-negative in 2I
    // signed bits, and the sum of three stays below 2^(2I) unsigned.
    logic signed [QWidth-1:0] square_x, square_y, square_z;
    logic        [QWidth-1:0] q;
    assign square_x = QWidth'($signed(v_in[0 +: I])) * QWidth'($signed(v_in[0 +: I]));
    assign square_y = QWidth'($signed(v_in[I +: I])) * QWidth'($signed(v_in[I +: I]));
    assign square_z = QWidth'($signed(v_in[2*I +: I])) * QWidth'($signed(v_in[2*I +: I]));
    assign q = $unsigned(square_x) + $unsigned(square_y) + $unsigned(square_z);

    logic [QWidth-1:0] q_d, q_q;
    logic [3*I-1:0]    v_d, v_q;

    // ------------------------------------------------------------ 2 look up
    logic [ShiftBits-1:0] top_digit;  // P
    always_comb begin
      top_digit = '0;
      for (int unsigned p = 0; p < I; p++) begin
        if (q_q[2*p +: 2] != 2'b00) top_digit = ShiftBits'(p);
      end
    end

    logic                 zero;
    logic [ShiftBits-1:0] shift;  // k = f + 1 - P
    logic [QWidth-1:0]    normalized;  // n = q 4^k, top digit not zero
    logic [A-1:0]         address;
    assign zero       = q_q == '0;
    assign shift      = ShiftBits'(F + 1) - top_digit;
    assign normalized = q_q << {shift, 1'b0};
    // A zero vector has no address; 0 keeps the read inside the table.
    assign address    = zero ? '0 : normalized[QWidth-1 -: A] - AddrBias;

    logic [Er-1:0] rsqrt_rom [0:Entries-1];
    initial begin
      $readmemh(RsqrtFile, rsqrt_rom);
    end

    logic [Er-1:0]         y_d, y_q;
    logic [CarryWidth-1:0] carry2_d, carry2_q;

    logic signed [YWidth-1:0]     y_final;
    logic        [CarryWidth-1:0] carry_final;

    if (Newton) begin : g_newton
      // m = n >> 4, u0.2f; m_e = align(m, 2f -> e) <= 2^e.
      localparam int unsigned MeWidth  = E + 2;
      localparam int unsigned SqWidth  = E + 6;  // y2 <= 2^(e+4)
      localparam int unsigned TWidth   = E + 6;  // t <= 2^(e+4)
      localparam int unsigned DiffWidth = E + 6;  // 3 2^e - t in [-13 2^e, 3 2^e]
      logic signed [MeWidth-1:0] m_e;
      bm_align #(
        .InWidth (2 * F + 1),
        .FromFrac(2 * F),
        .ToFrac  (E),
        .Mode    (RenormRounding),
        .OutWidth(MeWidth)
      ) u_align_m (
        .value_i({1'b0, normalized[QWidth-1:4]}),
        .value_o(m_e)
      );
      logic unused_normalized_low;
      assign unused_normalized_low = ^normalized[3:0];

      logic signed [MeWidth-1:0] m_e_d, m_e_q;

      // -------------------------------------------------------- 3 y2 = y y
      localparam int unsigned YSquareWidth = 2 * E + 5;
      logic signed [YSquareWidth-1:0] y_square;
      logic signed [SqWidth-1:0]      y2;
      assign y_square = YSquareWidth'($signed({1'b0, y_q})) * YSquareWidth'($signed({1'b0, y_q}));
      bm_align #(
        .InWidth (YSquareWidth),
        .FromFrac(2 * E),
        .ToFrac  (E),
        .Mode    (RenormRounding),
        .OutWidth(SqWidth)
      ) u_round_y2 (
        .value_i(y_square),
        .value_o(y2)
      );

      logic signed [SqWidth-1:0]    y2_d, y2_q;
      logic signed [MeWidth-1:0]    m_e_q3_d, m_e_q3;
      logic        [Er-1:0]         y_q3_d, y_q3;
      logic        [CarryWidth-1:0] carry3_d, carry3_q;

      // -------------------------------------------------------- 4 t = m_e y2
      localparam int unsigned MProductWidth = MeWidth + SqWidth;
      logic signed [MProductWidth-1:0] m_y2;
      logic signed [TWidth-1:0]        t;
      assign m_y2 = MProductWidth'(m_e_q3) * MProductWidth'(y2_q);
      bm_align #(
        .InWidth (MProductWidth),
        .FromFrac(2 * E),
        .ToFrac  (E),
        .Mode    (RenormRounding),
        .OutWidth(TWidth)
      ) u_round_t (
        .value_i(m_y2),
        .value_o(t)
      );

      logic signed [TWidth-1:0]     t_d, t_q;
      logic        [Er-1:0]         y_q4_d, y_q4;
      logic        [CarryWidth-1:0] carry4_d, carry4_q;

      // -------------------------------------------------------- 5 y (3 - t) / 2
      localparam int unsigned StepWidth = Er + 1 + DiffWidth;
      logic signed [DiffWidth-1:0] diff;
      logic signed [StepWidth-1:0] step;
      logic signed [YWidth-1:0]    y_refined;
      assign diff = DiffWidth'(3 * (1 << E)) - t_q;
      assign step = StepWidth'($signed({1'b0, y_q4})) * StepWidth'(diff);
      bm_align #(
        .InWidth (StepWidth),
        .FromFrac(2 * E + 1),
        .ToFrac  (E),
        .Mode    (RenormRounding),
        .OutWidth(YWidth)
      ) u_round_y (
        .value_i(step),
        .value_o(y_refined)
      );

      logic signed [YWidth-1:0]     y_refined_d, y_refined_q;
      logic        [CarryWidth-1:0] carry5_d, carry5_q;

      always_comb begin
        m_e_d       = m_e_q;
        y2_d        = y2_q;
        m_e_q3_d    = m_e_q3;
        y_q3_d      = y_q3;
        carry3_d    = carry3_q;
        t_d         = t_q;
        y_q4_d      = y_q4;
        carry4_d    = carry4_q;
        y_refined_d = y_refined_q;
        carry5_d    = carry5_q;
        if (advance) begin
          m_e_d       = m_e;
          y2_d        = y2;
          m_e_q3_d    = m_e_q;
          y_q3_d      = y_q;
          carry3_d    = carry2_q;
          t_d         = t;
          y_q4_d      = y_q3;
          carry4_d    = carry3_q;
          y_refined_d = y_refined;
          carry5_d    = carry4_q;
        end
      end

      always_ff @(posedge clk_i) begin
        m_e_q       <= m_e_d;
        y2_q        <= y2_d;
        m_e_q3      <= m_e_q3_d;
        y_q3        <= y_q3_d;
        carry3_q    <= carry3_d;
        t_q         <= t_d;
        y_q4        <= y_q4_d;
        carry4_q    <= carry4_d;
        y_refined_q <= y_refined_d;
        carry5_q    <= carry5_d;
      end

      assign y_final     = y_refined_q;
      assign carry_final = carry5_q;
    end else begin : g_table
      assign y_final     = YWidth'($signed({1'b0, y_q}));
      assign carry_final = carry2_q;
      // m itself is only needed for the Newton step.
      logic unused_normalized_low;
      assign unused_normalized_low = ^normalized[QWidth-A-1:0];
    end

    // ------------------------------------------------------------ L-1 scale
    // k and the zero flag pass on to the narrow stage with v in the carry.
    logic [3*I-1:0] v_final;
    assign v_final = carry_final[CarryWidth-1 -: 3*I];

    logic signed [ProdWidth-1:0] product_x, product_y, product_z;
    assign product_x = ProdWidth'($signed(v_final[0 +: I])) * ProdWidth'(y_final);
    assign product_y = ProdWidth'($signed(v_final[I +: I])) * ProdWidth'(y_final);
    assign product_z = ProdWidth'($signed(v_final[2*I +: I])) * ProdWidth'(y_final);

    logic signed [3*ProdWidth-1:0] products_d, products_q;
    logic        [CarryWidth-1:0]  carry_scale_d, carry_scale_q;

    // ------------------------------------------------------------ L narrow
    logic [3*I-1:0]       v_scale;
    logic [ShiftBits-1:0] shift_scale;
    logic                 zero_scale;
    assign {v_scale, shift_scale, zero_scale} = carry_scale_q;

    logic [3*I-1:0] unit_vector;
    logic [2:0]     component_saturated;
    for (genvar c = 0; c < 3; c++) begin : g_component
      logic signed [WideWidth-1:0]  shifted;
      logic signed [RoundWidth-1:0] rounded;
      logic signed [I-1:0]          component;
      assign shifted = WideWidth'($signed(products_q[c*ProdWidth +: ProdWidth])) <<< shift_scale;
      bm_round #(
        .InWidth(WideWidth),
        .Shift  (E + 2),
        .Mode   (RenormRounding)
      ) u_round (
        .value_i(shifted),
        .value_o(rounded)
      );
      bm_saturate #(
        .InWidth (RoundWidth),
        .OutWidth(I)
      ) u_saturate (
        .value_i    (rounded),
        .value_o    (component),
        .saturated_o(component_saturated[c])
      );
      assign unit_vector[c*I +: I] = component;
    end
    assign vector_saturated[j] = ~zero_scale & (|component_saturated);

    logic [3*I-1:0] out_d, out_q;

    always_comb begin
      q_d           = q_q;
      v_d           = v_q;
      y_d           = y_q;
      carry2_d      = carry2_q;
      products_d    = products_q;
      carry_scale_d = carry_scale_q;
      out_d         = out_q;
      if (advance) begin
        // 1
        q_d = q;
        v_d = v_in;
        // 2
        y_d      = rsqrt_rom[address];
        carry2_d = {v_q, shift, zero};
        // L-1
        products_d    = {product_z, product_y, product_x};
        carry_scale_d = carry_final;
        // L
        out_d = zero_scale ? v_scale : unit_vector;
      end
    end

    // Data registers need no reset: nothing reads them while their valid is low.
    always_ff @(posedge clk_i) begin
      q_q           <= q_d;
      v_q           <= v_d;
      y_q           <= y_d;
      carry2_q      <= carry2_d;
      products_q    <= products_d;
      carry_scale_q <= carry_scale_d;
      out_q         <= out_d;
    end

    if (j == 0) begin : g_light_out
      assign light_o = out_q;
    end else begin : g_half_out
      assign half_o = out_q;
    end
  end

  logic saturated_d, saturated_q;

  always_comb begin
    valid_d     = valid_q;
    user_d      = user_q;
    saturated_d = saturated_q;
    if (advance) begin
      valid_d     = {valid_q[Latency-2:0], valid_i};
      user_d      = {user_q[(Latency-1)*UserWidth-1:0], user_i};
      saturated_d = |vector_saturated;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else begin
      valid_q <= valid_d;
    end
  end

  always_ff @(posedge clk_i) begin
    user_q      <= user_d;
    saturated_q <= saturated_d;
  end

  assign valid_o     = valid_q[Latency-1];
  assign saturated_o = saturated_q;
  assign user_o      = user_q[Latency*UserWidth-1 -: UserWidth];

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({light_i, half_i, user_i})),
    .OutWidth($bits({light_o, half_o, saturated_o, user_o})),
    .Limit   (Latency),
    .Unit    ("bm_renormalize"),
    .Items   ("fragments")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({light_i, half_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({light_o, half_o, saturated_o, user_o})
  );
`endif

endmodule
