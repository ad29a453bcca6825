// L1, rotate into the tangent frame (DATAPATH.md section 2, `rotate_into_frame`),
// with three rotators shared by the six rotations of a triangle: the unit that
// microarchitecture.l1 = {latency 4, ii 2} stands for. Ports, parameters,
// results and saturation flags are those of bm_l1_rotate (the full-rate unit:
// six rotators, 54 multipliers, one triangle per cycle), so either can sit in
// the pipe; this one has 27 multipliers and takes a triangle every second
// cycle.
//
// Schedule (Latency = 3 cycles from acceptance to valid_o, initiation
// interval 2; the default stage latency of 4 leaves one cycle for bm_pipe's
// delay line). Rotator k belongs to vertex k: its rows t_k, b_k, n_k, three
// products and their sum each, make one rotation M_k v. It rotates l_k on the
// accept cycle and h_k on the next; nine narrowers follow a cycle behind.
//   cycle a      accept; rotators: M_k l_k from the input ports, the exact
//                sums into dot_q; t, b, n and h into the hold registers
//   cycle a + 1  rotators: M_k h_k from the hold registers into dot_q;
//                narrowers: l' from dot_q into the output register light_o
//   cycle a + 2  narrowers: h' from dot_q into half_o; saturated_o[k] becomes
//                l'_k's flag or h'_k's; a new triangle may be accepted
//   cycle a + 3  valid_o
// Widths and rounding are bm_l1_rotate's: the exact sum p_r has (F - 2) +
// (Vb - 2) fraction bits and F + Vb + 2 bits (F = FrameBits, Vb =
// VectorBits); then round(p_r, (F - 2) + (Vb - 2) - (V - 2), VertexRounding)
// and sat to s2.(V - 2) (V = VertexBits). Taking l first lets l's words go
// straight from the ports into the multipliers while h's and the frame wait
// in registers (27 F + 9 Vb bits, the price of the sharing besides the
// operand multiplexers), and lets the output register keep l' while h' is
// narrowed, so the nine sums and nine narrowers serve l and h in turn. In
// Yosys at the defaults this is about half bm_l1_rotate's cells, with about
// 30% more flip-flops and one more logic level (the multiplexer).
//
// Port layout: as bm_l1_rotate (component c of vertex k is the field
// [(3k + c) W +: W] of each bus; saturated_o[k] covers l'_k and h'_k).
//
// Handshake. The input side: a raised valid_i and its data stay unchanged
// until ready_o (bm_stream_checker asserts it); the unit reads the data and
// user_i on the accept cycle only, so they may change right after it.
//   ready_o = (ready_i | ~valid_o) & ~busy
// busy (rotate_half_q, a register) is high from the cycle after an accept
// through the next cycle on which the unit advances, the cycle the h
// rotations take the rotators: the cycle right after the accept unless the
// output is stalled. So ready_o is low on the cycle after every accept,
// whatever ready_i does. The output side: valid_o is a register output,
// never a function of ready_i in the same cycle, and a raised valid_o and
// its data stay until ready_i. The unit advances as a whole on a cycle with
// ready_i | ~valid_o and otherwise holds every register. With ready_i high a
// triangle accepted on cycle a leaves on a + 3, and triangles offered
// continuously are accepted every second cycle. At most two triangles are
// inside: one at the output, one whose h rotations wait behind it. In
// bm_pipe's shell (issue at most every Ii = 2 cycles, ready_i tied high) the
// unit is never back-pressured and ready_o is high whenever the shell issues.
//
// Parameters: as bm_l1_rotate (bm_pkg's defaults; other sets with -G).
module bm_l1_rotate_shared #(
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

  // Cycles from acceptance to valid_o without back-pressure, and between
  // two acceptances at the fastest (the header's schedule).
  localparam int unsigned Latency = bm_pkg::L1SharedLatency;
  localparam int unsigned Ii      = 2;
  // Triangles accepted and not yet taken, at most: one at the output, one
  // behind it.
  localparam int unsigned InFlightLimit = (Latency + Ii - 1) / Ii;

  localparam int unsigned ProductWidth = FrameBits + VectorBits;
  localparam int unsigned SumWidth     = FrameBits + VectorBits + 2;
  localparam int unsigned SumFrac      = (FrameBits - 2) + (VectorBits - 2);
  localparam int unsigned OutFrac      = VertexBits - 2;
  // bm_align's result: the exact left shift, or the rounded quotient with its
  // carry bit.
  localparam int unsigned NarrowWidth = (OutFrac > SumFrac) ? SumWidth + OutFrac - SumFrac
                                                            : SumWidth - (SumFrac - OutFrac) + 1;

  // ---------------------------------------------------------------- control
  // rotate_half_q (busy): the triangle accepted on the last advance has its
  // h rotations due, cycle a + 1 or later if the output stalls (dot_q holds
  // l's sums). narrow_half_q: cycle a + 2 (dot_q holds h's sums, light_o
  // already holds l'). valid_q: the output register is full.
  logic rotate_half_d, rotate_half_q;
  logic narrow_half_d, narrow_half_q;
  logic valid_d, valid_q;
  logic advance, accept;

  assign advance = ready_i | ~valid_q;
  assign ready_o = advance & ~rotate_half_q;
  assign accept  = valid_i & ready_o;

  always_comb begin
    rotate_half_d = rotate_half_q;
    narrow_half_d = narrow_half_q;
    valid_d       = valid_q;
    if (advance) begin
      rotate_half_d = accept;
      narrow_half_d = rotate_half_q;
      valid_d       = narrow_half_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rotate_half_q <= 1'b0;
      narrow_half_q <= 1'b0;
      valid_q       <= 1'b0;
    end else begin
      rotate_half_q <= rotate_half_d;
      narrow_half_q <= narrow_half_d;
      valid_q       <= valid_d;
    end
  end

  logic load_dot, load_light, load_half;
  assign load_dot   = advance & (accept | rotate_half_q);
  assign load_light = advance & rotate_half_q;
  assign load_half  = advance & narrow_half_q;

  // ---------------------------------------------------------------- hold
  // The frame and h of the accepted triangle, for its second cycle.
  logic [9*FrameBits-1:0]  tangent_d, tangent_q;
  logic [9*FrameBits-1:0]  bitangent_d, bitangent_q;
  logic [9*FrameBits-1:0]  normal_d, normal_q;
  logic [9*VectorBits-1:0] held_half_d, held_half_q;
  logic [UserWidth-1:0]    held_user_d, held_user_q;

  always_comb begin
    tangent_d   = tangent_q;
    bitangent_d = bitangent_q;
    normal_d    = normal_q;
    held_half_d = held_half_q;
    held_user_d = held_user_q;
    if (accept) begin
      tangent_d   = tangent_i;
      bitangent_d = bitangent_i;
      normal_d    = normal_i;
      held_half_d = half_i;
      held_user_d = user_i;
    end
  end

  // The rotators' operands: the ports on the accept cycle, the hold registers
  // on the next.
  logic [9*FrameBits-1:0]  rotate_tangent, rotate_bitangent, rotate_normal;
  logic [9*VectorBits-1:0] rotate_vector;

  always_comb begin
    rotate_tangent   = tangent_i;
    rotate_bitangent = bitangent_i;
    rotate_normal    = normal_i;
    rotate_vector    = light_i;
    if (rotate_half_q) begin
      rotate_tangent   = tangent_q;
      rotate_bitangent = bitangent_q;
      rotate_normal    = normal_q;
      rotate_vector    = held_half_q;
    end
  end

  // Row i is vertex i / 3, row i % 3 (0 = t, 1 = b, 2 = n) of its rotator;
  // its narrowed result is component i % 3 of l'_(i / 3) or h'_(i / 3).
  logic [8:0]              row_saturated;
  logic [9*VertexBits-1:0] narrowed_rows;

  for (genvar i = 0; i < 9; i++) begin : g_row
    localparam int unsigned Vertex = i / 3;
    localparam int unsigned Row    = i % 3;

    logic [3*FrameBits-1:0]  frame_row;
    logic [3*VectorBits-1:0] vector;
    if (Row == 0) begin : g_t
      assign frame_row = rotate_tangent[3*Vertex*FrameBits +: 3*FrameBits];
    end else if (Row == 1) begin : g_b
      assign frame_row = rotate_bitangent[3*Vertex*FrameBits +: 3*FrameBits];
    end else begin : g_n
      assign frame_row = rotate_normal[3*Vertex*FrameBits +: 3*FrameBits];
    end
    assign vector = rotate_vector[3*Vertex*VectorBits +: 3*VectorBits];

    // ------------------------------------------------------------ rotate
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

    always_comb begin
      dot_d = dot_q;
      if (load_dot) begin
        dot_d = dot;
      end
    end

    // Data registers need no reset: nothing reads them while their valid is low.
    always_ff @(posedge clk_i) begin
      dot_q <= dot_d;
    end

    // ------------------------------------------------------------ narrow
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
    assign narrowed_rows[i*VertexBits +: VertexBits] = component;
  end

  // ---------------------------------------------------------------- output
  // light_o takes l' on cycle a + 1 and holds it while h' is narrowed;
  // saturated_o takes l's flags then and adds h's on cycle a + 2.
  logic [9*VertexBits-1:0] light_d, light_q;
  logic [9*VertexBits-1:0] half_d, half_q;
  logic [2:0]              vertex_saturated;
  logic [2:0]              saturated_d, saturated_q;
  logic [UserWidth-1:0]    user_d, user_q;

  always_comb begin
    for (int k = 0; k < 3; k++) begin
      vertex_saturated[k] = |row_saturated[3*k +: 3];
    end
  end

  always_comb begin
    light_d     = light_q;
    half_d      = half_q;
    saturated_d = saturated_q;
    user_d      = user_q;
    if (load_light) begin
      light_d     = narrowed_rows;
      saturated_d = vertex_saturated;
    end
    if (load_half) begin
      half_d      = narrowed_rows;
      saturated_d = saturated_q | vertex_saturated;
      user_d      = held_user_q;
    end
  end

  always_ff @(posedge clk_i) begin
    tangent_q   <= tangent_d;
    bitangent_q <= bitangent_d;
    normal_q    <= normal_d;
    held_half_q <= held_half_d;
    held_user_q <= held_user_d;
    light_q     <= light_d;
    half_q      <= half_d;
    saturated_q <= saturated_d;
    user_q      <= user_d;
  end

  assign valid_o     = valid_q;
  assign light_o     = light_q;
  assign half_o      = half_q;
  assign saturated_o = saturated_q;
  assign user_o      = user_q;

`ifndef SYNTHESIS
  bm_stream_checker #(
    .InWidth ($bits({tangent_i, bitangent_i, normal_i, light_i, half_i, user_i})),
    .OutWidth($bits({light_o, half_o, saturated_o, user_o})),
    .Limit   (InFlightLimit),
    .Unit    ("bm_l1_rotate_shared"),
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
  // The schedule's invariants: the h narrowing (cycle a + 2) finds the output
  // register empty, so it never waits and the latency is fixed; and the two
  // later cycles of one triangle never overlap.
  assert property (@(posedge clk_i) disable iff (!rst_ni) narrow_half_q |-> !valid_q)
    else $error("bm_l1_rotate_shared: h' narrowed while the output is occupied");
  assert property (@(posedge clk_i) disable iff (!rst_ni) !(rotate_half_q && narrow_half_q))
    else $error("bm_l1_rotate_shared: two triangles in their second cycles");
`endif

endmodule
