// L2, interpolate (DATAPATH.md section 2, `first_weight` and `interpolate`),
// vector domain, for one fragment per transfer: l' and h' at the fragment as
// the barycentric blend of the triangle's l'_k and h'_k (k = 0, 1, 2), which
// come from L1 with every fragment of the triangle.
//
// Pipeline (Latency = 3 cycles, one fragment per cycle):
//   1 weights      w0 = max(0, 2^W - w1 - w2) (raw, u1.W), so that the three
//                  weights sum to one exactly whenever the host's allow it
//   2 interpolate  acc = w0 v_0 + w1 v_1 + w2 v_2 per component of l' and h':
//                  exact, W + V - 2 fraction bits, W + V + 3 bits wide
//   3 narrow       round(acc, W + V - 2 - (I - 2), InterpRounding), then sat
//                  to s2.(I - 2); one flag for the fragment
// (W = BaryFracBits, V = VertexBits, I = InterpBits.) Stage 2 has the same
// shape as L1's rotate stage (three products and their sum), so the two units
// share one longest path; w0 gets its own stage rather than lengthening it.
// Three stages also match the TLM's default microarchitecture.l2 = {latency 3,
// ii 1}.
//
// Port layout as bm_l1_rotate: component c of vertex k of light_i and half_i
// is the field [(3k + c) V +: V] (s2.(V - 2)), component c of light_o and
// half_o the field [c I +: I] (s2.(I - 2)). w1_i and w2_i are u1.W.
// saturated_o: a component of l' or h' saturated (the model's l2_saturated
// counter counts fragments).
//
// The angle domain (`interpolate_angles`) is not implemented here; see
// rtl/README.md.
//
// Parameters: the defaults are bm_pkg's, which are the parameter set's
// (params.hpp: host.bary_frac_bits, light_unit.vertex_bits, interp_bits,
// interp_rounding); other sets are passed with -G.
//
// Handshake: as bm_a3_shade. The whole pipeline advances when its output
// register is empty or being taken: ready_o = ready_i | ~valid_o.
module bm_l2_interpolate #(
  parameter int unsigned BaryFracBits   = bm_pkg::DefaultBaryFracBits,
  parameter int unsigned VertexBits     = bm_pkg::DefaultVertexBits,
  parameter int unsigned InterpBits     = bm_pkg::DefaultInterpBits,
  parameter int unsigned InterpRounding = bm_pkg::DefaultInterpRounding,
  parameter int unsigned UserWidth      = 1
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      valid_i,
  output logic                      ready_o,
  input  logic [9*VertexBits-1:0]   light_i,
  input  logic [9*VertexBits-1:0]   half_i,
  input  logic [BaryFracBits:0]     w1_i,
  input  logic [BaryFracBits:0]     w2_i,
  input  logic [UserWidth-1:0]      user_i,
  output logic                      valid_o,
  input  logic                      ready_i,
  output logic [3*InterpBits-1:0]   light_o,
  output logic [3*InterpBits-1:0]   half_o,
  output logic                      saturated_o,
  output logic [UserWidth-1:0]      user_o
);

  localparam int unsigned Latency = bm_pkg::L2Latency;

  localparam int unsigned W          = BaryFracBits;
  localparam int unsigned WeightBits = W + 1;  // u1.W
  localparam int unsigned AccWidth   = W + VertexBits + 3;
  localparam int unsigned AccFrac    = W + VertexBits - 2;
  localparam int unsigned OutFrac    = InterpBits - 2;
  localparam int unsigned NarrowWidth = (OutFrac > AccFrac) ? AccWidth + OutFrac - AccFrac
                                                            : AccWidth - (AccFrac - OutFrac) + 1;

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  // ---------------------------------------------------------------- 1 weights
  // 2^W - w1 - w2 lies in (-2^(W+2), 2^W]: W + 3 bits with a sign. After the
  // clamp at zero it fits u1.W, so bit W + 1 is always zero.
  logic signed [W+2:0]     w0_wide;
  logic [WeightBits-1:0]   w0;
  assign w0_wide = (W + 3)'(1 << W) - (W + 3)'(w1_i) - (W + 3)'(w2_i);
  assign w0      = w0_wide[W+2] ? '0 : w0_wide[W:0];
  logic unused_w0_top;
  assign unused_w0_top = w0_wide[W+1];

  logic                    valid_d, valid_q;  // stage 1
  logic [WeightBits-1:0]   w0_d, w0_q, w1_d, w1_q, w2_d, w2_q;
  logic [9*VertexBits-1:0] light_d, light_q, half_d, half_q;
  logic [UserWidth-1:0]    user_d, user_q;

  logic                    valid_q2_d, valid_q2;  // stage 2
  logic [UserWidth-1:0]    user_q2_d, user_q2;

  // Component i is vector i / 3 (0 = l', 1 = h'), axis i % 3.
  logic [5:0] component_saturated;

  for (genvar i = 0; i < 6; i++) begin : g_component
    localparam int unsigned Axis   = i % 3;
    localparam bit          IsHalf = i >= 3;

    // This component at the three vertices.
    logic signed [VertexBits-1:0] v0, v1, v2;
    if (IsHalf) begin : g_h
      assign v0 = half_q[Axis*VertexBits +: VertexBits];
      assign v1 = half_q[(3 + Axis)*VertexBits +: VertexBits];
      assign v2 = half_q[(6 + Axis)*VertexBits +: VertexBits];
    end else begin : g_l
      assign v0 = light_q[Axis*VertexBits +: VertexBits];
      assign v1 = light_q[(3 + Axis)*VertexBits +: VertexBits];
      assign v2 = light_q[(6 + Axis)*VertexBits +: VertexBits];
    end

    // ------------------------------------------------------------ 2 interpolate
    // Each w_k v_k lies in (-2^(W+V), 2^(W+V)) raw; the sum of three needs
    // two bits more, and AccWidth (DATAPATH.md's width) holds it.
    logic signed [AccWidth-1:0] acc;
    assign acc = AccWidth'($signed({1'b0, w0_q})) * AccWidth'(v0)
               + AccWidth'($signed({1'b0, w1_q})) * AccWidth'(v1)
               + AccWidth'($signed({1'b0, w2_q})) * AccWidth'(v2);

    logic signed [AccWidth-1:0] acc_d, acc_q;

    // ------------------------------------------------------------ 3 narrow
    logic signed [NarrowWidth-1:0] narrowed;
    bm_align #(
      .InWidth (AccWidth),
      .FromFrac(AccFrac),
      .ToFrac  (OutFrac),
      .Mode    (InterpRounding),
      .OutWidth(NarrowWidth)
    ) u_narrow (
      .value_i(acc_q),
      .value_o(narrowed)
    );

    logic signed [InterpBits-1:0] component;
    bm_saturate #(
      .InWidth (NarrowWidth),
      .OutWidth(InterpBits)
    ) u_saturate (
      .value_i    (narrowed),
      .value_o    (component),
      .saturated_o(component_saturated[i])
    );

    logic signed [InterpBits-1:0] component_d, component_q;

    always_comb begin
      acc_d       = acc_q;
      component_d = component_q;
      if (advance) begin
        acc_d       = acc;
        component_d = component;
      end
    end

    // Data registers need no reset: nothing reads them while their valid is low.
    always_ff @(posedge clk_i) begin
      acc_q       <= acc_d;
      component_q <= component_d;
    end

    if (IsHalf) begin : g_half_out
      assign half_o[Axis*InterpBits +: InterpBits] = component_q;
    end else begin : g_light_out
      assign light_o[Axis*InterpBits +: InterpBits] = component_q;
    end
  end

  logic                 valid_q3_d, valid_q3;  // stage 3
  logic                 saturated_d, saturated_q;
  logic [UserWidth-1:0] user_q3_d, user_q3;

  always_comb begin
    valid_d     = valid_q;
    w0_d        = w0_q;
    w1_d        = w1_q;
    w2_d        = w2_q;
    light_d     = light_q;
    half_d      = half_q;
    user_d      = user_q;
    valid_q2_d  = valid_q2;
    user_q2_d   = user_q2;
    valid_q3_d  = valid_q3;
    saturated_d = saturated_q;
    user_q3_d   = user_q3;
    if (advance) begin
      // 1
      valid_d = valid_i;
      w0_d    = w0;
      w1_d    = w1_i;
      w2_d    = w2_i;
      light_d = light_i;
      half_d  = half_i;
      user_d  = user_i;
      // 2
      valid_q2_d = valid_q;
      user_q2_d  = user_q;
      // 3
      valid_q3_d  = valid_q2;
      saturated_d = |component_saturated;
      user_q3_d   = user_q2;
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
    w0_q        <= w0_d;
    w1_q        <= w1_d;
    w2_q        <= w2_d;
    light_q     <= light_d;
    half_q      <= half_d;
    user_q      <= user_d;
    user_q2     <= user_q2_d;
    saturated_q <= saturated_d;
    user_q3     <= user_q3_d;
  end

  assign valid_o     = valid_q3;
  assign saturated_o = saturated_q;
  assign user_o      = user_q3;

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({light_i, half_i, w1_i, w2_i, user_i})),
    .OutWidth($bits({light_o, half_o, saturated_o, user_o})),
    .Limit   (Latency),
    .Unit    ("bm_l2_interpolate"),
    .Items   ("fragments")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({light_i, half_i, w1_i, w2_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({light_o, half_o, saturated_o, user_o})
  );
`endif

endmodule
