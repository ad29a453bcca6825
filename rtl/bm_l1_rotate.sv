// L1, rotate into the tangent frame (DATAPATH.md section 2, `rotate_into_frame`),
// for one triangle per transfer: l'_k = M_k l_k and h'_k = M_k h_k at each of
// its three vertices k, where the rows of M_k are the vertex's t, b and n.
// That is six rotations (18 dot products, 54 multipliers), so a whole triangle
// is accepted every cycle.
//
// Pipeline (Latency = 2 cycles, one triangle per cycle):
//   1 rotate  p_r = t_r x + ... for every row r of every rotation: three
//             products and their sum, exact, (F - 2) + (Vb - 2) fraction bits,
//             F + Vb + 2 bits wide (F = FrameBits, Vb = VectorBits)
//   2 narrow  round(p_r, (F - 2) + (Vb - 2) - (V - 2), VertexRounding), then
//             sat to s2.(V - 2) (V = VertexBits); one flag per vertex
// A 16 x 16 multiply and the three-term sum are about 43 logic levels in Yosys,
// below A3's product-to-sum stage, so splitting stage 1 would only add
// flip-flops (54 products instead of 18 sums).
//
// Port layout. Each bus holds three vertices of three components; component c
// (0 = x, 1 = y, 2 = z) of vertex k is the field [(3k + c) W +: W] of W bits.
// Yosys 0.23 accepts neither unpacked-array ports nor packed 2-D arrays
// reliably, hence flat buses. tangent_i, bitangent_i and normal_i are the rows
// t, b, n of M (s2.(F - 2)); light_i and half_i are l and h in world space
// (s2.(Vb - 2)); light_o and half_o are l'_k and h'_k (s2.(V - 2)).
// saturated_o[k] is set when a component of l'_k or h'_k saturated: the
// model's l1_saturated counter counts vertices, so it adds these three bits.
//
// Parameters: the defaults are bm_pkg's, which are the parameter set's
// (params.hpp: host.frame_bits, host.vector_bits, light_unit.vertex_bits,
// light_unit.vertex_rounding); other sets are passed with -G.
//
// Relation to the TLM model: microarchitecture.l1 is a scheduling figure
// ({latency 4, ii 2} by default: six rotations on three rotators). This unit
// is the full-rate variant, so a cycle-exact comparison with it runs the TLM
// with l1 = {latency 2, ii 1} (see rtl/README.md).
//
// Handshake: as bm_a3_shade. The whole pipeline advances when its output
// register is empty or being taken: ready_o = ready_i | ~valid_o.
module bm_l1_rotate #(
  parameter int unsigned FrameBits      = bm_pkg::DefaultFrameBits,
  parameter int unsigned VectorBits     = bm_pkg::DefaultVectorBits,
  parameter int unsigned VertexBits     = bm_pkg::DefaultVertexBits,
  parameter int unsigned VertexRounding = bm_pkg::DefaultVertexRounding,
  parameter int unsigned UserWidth      = 1
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      valid_i,
  output logic                      ready_o,
  input  logic [9*FrameBits-1:0]    tangent_i,
  input  logic [9*FrameBits-1:0]    bitangent_i,
  input  logic [9*FrameBits-1:0]    normal_i,
  input  logic [9*VectorBits-1:0]   light_i,
  input  logic [9*VectorBits-1:0]   half_i,
  input  logic [UserWidth-1:0]      user_i,
  output logic                      valid_o,
  input  logic                      ready_i,
  output logic [9*VertexBits-1:0]   light_o,
  output logic [9*VertexBits-1:0]   half_o,
  output logic [2:0]                saturated_o,
  output logic [UserWidth-1:0]      user_o
);

  localparam int unsigned Latency = bm_pkg::L1Latency;

  localparam int unsigned ProductWidth = FrameBits + VectorBits;
  localparam int unsigned SumWidth     = FrameBits + VectorBits + 2;
  localparam int unsigned SumFrac      = (FrameBits - 2) + (VectorBits - 2);
  localparam int unsigned OutFrac      = VertexBits - 2;
  // bm_align's result: the exact left shift, or the rounded quotient with its
  // carry bit.
  localparam int unsigned NarrowWidth = (OutFrac > SumFrac) ? SumWidth + OutFrac - SumFrac
                                                            : SumWidth - (SumFrac - OutFrac) + 1;

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  logic                 valid_d, valid_q;        // stage 1
  logic [UserWidth-1:0] user_d, user_q;
  logic                 valid_q2_d, valid_q2;    // stage 2
  logic [UserWidth-1:0] user_q2_d, user_q2;

  // Rotation i is vertex i / 6, vector (i / 3) % 2 (0 = l, 1 = h), row i % 3
  // (0 = t, 1 = b, 2 = n).
  logic [17:0] row_saturated;

  for (genvar i = 0; i < 18; i++) begin : g_row
    localparam int unsigned Vertex = i / 6;
    localparam int unsigned Row    = i % 3;
    localparam bit          IsHalf = ((i / 3) % 2) == 1;

    logic [3*FrameBits-1:0]  frame_row;
    logic [3*VectorBits-1:0] vector;
    if (Row == 0) begin : g_t
      assign frame_row = tangent_i[3*Vertex*FrameBits +: 3*FrameBits];
    end else if (Row == 1) begin : g_b
      assign frame_row = bitangent_i[3*Vertex*FrameBits +: 3*FrameBits];
    end else begin : g_n
      assign frame_row = normal_i[3*Vertex*FrameBits +: 3*FrameBits];
    end
    if (IsHalf) begin : g_h
      assign vector = half_i[3*Vertex*VectorBits +: 3*VectorBits];
    end else begin : g_l
      assign vector = light_i[3*Vertex*VectorBits +: 3*VectorBits];
    end

    // ------------------------------------------------------------ 1 rotate
    // Each product of two s2 values lies in [-4, 4], which ProductWidth holds;
    // the sum of three needs two bits more.
    logic signed [ProductWidth-1:0] product_x, product_y, product_z;
    logic signed [SumWidth-1:0]     dot;
    assign product_x = ProductWidth'($signed(frame_row[0 +: FrameBits]))
                     * ProductWidth'($signed(vector[0 +: VectorBits]));
    assign product_y = ProductWidth'($signed(frame_row[FrameBits +: FrameBits]))
                     * ProductWidth'($signed(vector[VectorBits +: VectorBits]));
    assign product_z = ProductWidth'($signed(frame_row[2*FrameBits +: FrameBits]))
                     * ProductWidth'($signed(vector[2*VectorBits +: VectorBits]));
    assign dot = SumWidth'(product_x) + SumWidth'(product_y) + SumWidth'(product_z);

    logic signed [SumWidth-1:0] dot_d, dot_q;

    // ------------------------------------------------------------ 2 narrow
    logic signed [NarrowWidth-1:0] narrowed;
    bm_align #(
      .InWidth (SumWidth),
      .FromFrac(SumFrac),
      .ToFrac  (OutFrac),
      .Mode    (VertexRounding),
      .OutWidth(NarrowWidth)
    ) u_narrow (
      .value_i(dot_q),
      .value_o(narrowed)
    );

    logic signed [VertexBits-1:0] component;
    logic                         saturated;
    bm_saturate #(
      .InWidth (NarrowWidth),
      .OutWidth(VertexBits)
    ) u_saturate (
      .value_i    (narrowed),
      .value_o    (component),
      .saturated_o(saturated)
    );
    assign row_saturated[i] = saturated;

    logic signed [VertexBits-1:0] component_d, component_q;

    always_comb begin
      dot_d       = dot_q;
      component_d = component_q;
      if (advance) begin
        dot_d       = dot;
        component_d = component;
      end
    end

    // Data registers need no reset: nothing reads them while their valid is low.
    always_ff @(posedge clk_i) begin
      dot_q       <= dot_d;
      component_q <= component_d;
    end

    if (IsHalf) begin : g_half_out
      assign half_o[(3*Vertex + Row)*VertexBits +: VertexBits] = component_q;
    end else begin : g_light_out
      assign light_o[(3*Vertex + Row)*VertexBits +: VertexBits] = component_q;
    end
  end

  logic [2:0] saturated_d, saturated_q;

  always_comb begin
    valid_d     = valid_q;
    user_d      = user_q;
    valid_q2_d  = valid_q2;
    user_q2_d   = user_q2;
    saturated_d = saturated_q;
    if (advance) begin
      valid_d    = valid_i;
      user_d     = user_i;
      valid_q2_d = valid_q;
      user_q2_d  = user_q;
      for (int k = 0; k < 3; k++) begin
        saturated_d[k] = |row_saturated[6*k +: 6];
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q  <= 1'b0;
      valid_q2 <= 1'b0;
    end else begin
      valid_q  <= valid_d;
      valid_q2 <= valid_q2_d;
    end
  end

  always_ff @(posedge clk_i) begin
    user_q      <= user_d;
    user_q2     <= user_q2_d;
    saturated_q <= saturated_d;
  end

  assign valid_o     = valid_q2;
  assign saturated_o = saturated_q;
  assign user_o      = user_q2;

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({tangent_i, bitangent_i, normal_i, light_i, half_i, user_i})),
    .OutWidth($bits({light_o, half_o, saturated_o, user_o})),
    .Limit   (Latency),
    .Unit    ("bm_l1_rotate"),
    .Items   ("triangles")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({tangent_i, bitangent_i, normal_i, light_i, half_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({light_o, half_o, saturated_o, user_o})
  );
`endif

endmodule
