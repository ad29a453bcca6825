// The footprint of the filtering A2 (DATAPATH.md section 5a,
// model::fixed_footprint), purely combinational: from a fragment's u, v
// (u0.U; a clamped coordinate may be exactly 1, so U + 1 bits) and lambda
// (u4.Lambda), and the texture's size, level count and edge mode, the one
// or two levels it reads and, per level, the columns, rows and fractions
// of its 2 x 2 taps and the level's weight.
//
// Levels, with lambda = l + f (f of Lambda bits):
//   bilinear   one level: l, or l + 1 when f > 1/2, at most the last; weight 2^Lambda
//   trilinear  l (at most the last) with weight 2^Lambda - f and l + 1 with
//              weight f; only l, weight 2^Lambda, when f = 0 or l is the last
// Taps of level L (W_L = max(1, W >> L), H_L likewise, OpenGL's sizes):
//   s = u W_L - 2^(U-1), i0 = s >> U, a = s mod 2^U (t, j0, b from v, H_L)
//   columns i0 and i0 + 1, rows j0 and j0 + 1, resolved by the edge mode
//   (golden::resolve_texel_index: wrap modulo the size, or clamp). For the
//   coordinates the host sends, i0 lies in [-1, W_L - 1], so the resolution
//   is one comparison at each end.
// The tap (row r, column c) of a level has the weight
//   (r ? b : 2^U - b) (c ? a : 2^U - a) level_weight,   2U + Lambda fraction bits;
// tap k of the footprint is level k / 4, row (k / 2) mod 2, column k mod 2.
module bm_a2_taps #(
  parameter int unsigned CoordBits   = 16,
  parameter int unsigned LevelBits   = 5,   // level indices and the level count
  parameter int unsigned UvFracBits  = 16,  // host.uv_frac_bits (U)
  parameter int unsigned LodFracBits = 4,   // host.lod_frac_bits (Lambda)
  parameter bit          Trilinear   = 1'b0
) (
  input  logic [UvFracBits:0]       u_i,
  input  logic [UvFracBits:0]       v_i,
  input  logic [LodFracBits+3:0]    lod_i,
  input  logic [CoordBits-1:0]      tex_width_i,
  input  logic [CoordBits-1:0]      tex_height_i,
  input  logic [LevelBits-1:0]      tex_levels_i,  // >= 1
  input  logic                      tex_wrap_i,    // 1: wrap, 0: clamp
  // level 0 of the footprint (the finer) and level 1 (the coarser, read
  // only when two_levels_o)
  output logic                      two_levels_o,
  output logic [2*LevelBits-1:0]    level_o,
  output logic [2*CoordBits-1:0]    level_width_o,
  output logic [2*CoordBits-1:0]    column0_o,
  output logic [2*CoordBits-1:0]    column1_o,
  output logic [2*CoordBits-1:0]    row0_o,
  output logic [2*CoordBits-1:0]    row1_o,
  output logic [2*UvFracBits-1:0]   frac_a_o,
  output logic [2*UvFracBits-1:0]   frac_b_o,
  output logic [2*LodFracBits+1:0]  level_weight_o  // u1.Lambda each
);

  localparam int unsigned LodBits   = LodFracBits + 4;
  localparam int unsigned LodWide   = LodBits + 1;
  localparam int unsigned UvBits    = UvFracBits + 1;
  localparam int unsigned SBits     = UvBits + CoordBits + 1;  // s, signed
  localparam int unsigned IndexBits = CoordBits + 2;           // i0, signed
  localparam logic [LodWide-1:0] LodOne  = LodWide'(1) << LodFracBits;
  localparam logic [LodWide-1:0] LodHalf = LodFracBits > 0 ? LodOne >> 1 : '0;

  // ---------------------------------------------------------------- levels
  logic [LodWide-1:0]   lod_wide, whole, fraction, last;
  logic [LodWide-1:0]   fine;
  logic                 two;
  assign lod_wide = LodWide'(lod_i);
  assign whole    = lod_wide >> LodFracBits;
  assign fraction = lod_wide - (whole << LodFracBits);
  assign last     = LodWide'(tex_levels_i) - LodWide'(1);

  logic [LodWide-1:0] weight_fine, weight_coarse;
  always_comb begin
    if (Trilinear) begin
      fine = whole > last ? last : whole;
      two  = (fraction != '0) && (fine < last);
    end else begin
      fine = whole + ((LodFracBits > 0 && fraction > LodHalf) ? LodWide'(1) : LodWide'(0));
      if (fine > last) fine = last;
      two = 1'b0;
    end
    weight_fine   = two ? LodOne - fraction : LodOne;
    weight_coarse = fraction;
  end

  assign two_levels_o = two;
  assign level_weight_o = {weight_coarse[LodFracBits:0], weight_fine[LodFracBits:0]};

  // ---------------------------------------------------------------- taps
  for (genvar l = 0; l < 2; l++) begin : g_level
    logic [LevelBits-1:0] level;
    logic [CoordBits-1:0] width, height;
    assign level  = LevelBits'(fine) + LevelBits'(l);
    assign width  = (tex_width_i >> level) == '0 ? CoordBits'(1) : tex_width_i >> level;
    assign height = (tex_height_i >> level) == '0 ? CoordBits'(1) : tex_height_i >> level;

    logic signed [SBits-1:0]     s, t;
    logic signed [IndexBits-1:0] i0, j0, i1, j1;
    assign s  = $signed(SBits'(u_i) * SBits'(width)) - $signed(SBits'(1) << (UvFracBits - 1));
    assign t  = $signed(SBits'(v_i) * SBits'(height)) - $signed(SBits'(1) << (UvFracBits - 1));
    assign i0 = IndexBits'(s >>> UvFracBits);
    assign j0 = IndexBits'(t >>> UvFracBits);
    assign i1 = i0 + IndexBits'(1);
    assign j1 = j0 + IndexBits'(1);

    logic signed [IndexBits-1:0] size_w, size_h;
    assign size_w = $signed({2'b00, width});
    assign size_h = $signed({2'b00, height});

    logic [CoordBits-1:0] column0, column1, row0, row1;
    always_comb begin
      column0 = i0 < 0 ? (tex_wrap_i ? width - CoordBits'(1) : '0) : CoordBits'(i0);
      column1 = i1 >= size_w ? (tex_wrap_i ? '0 : width - CoordBits'(1)) : CoordBits'(i1);
      row0    = j0 < 0 ? (tex_wrap_i ? height - CoordBits'(1) : '0) : CoordBits'(j0);
      row1    = j1 >= size_h ? (tex_wrap_i ? '0 : height - CoordBits'(1)) : CoordBits'(j1);
    end

    assign level_o[l*LevelBits +: LevelBits]       = level;
    assign level_width_o[l*CoordBits +: CoordBits] = width;
    assign column0_o[l*CoordBits +: CoordBits]     = column0;
    assign column1_o[l*CoordBits +: CoordBits]     = column1;
    assign row0_o[l*CoordBits +: CoordBits]        = row0;
    assign row1_o[l*CoordBits +: CoordBits]        = row1;
    assign frac_a_o[l*UvFracBits +: UvFracBits]    = s[UvFracBits-1:0];
    assign frac_b_o[l*UvFracBits +: UvFracBits]    = t[UvFracBits-1:0];

    // The index bits above the resolved ranges carry nothing.
    logic unused_high;
    assign unused_high = ^{s, t};
  end

  logic unused_lod;
  assign unused_lod = ^{weight_coarse, weight_fine, fine};

endmodule
