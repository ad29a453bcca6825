// One bump-mapping pipe (design.md section 1, TIMING.md section 1):
//
//   triangles --> L1 rotate [+ A1 per vertex] --setup FIFO--+
//   fragments ----------------------------------------------+--> L2 interpolate
//     [+ renormalize] --> A1 to angles (l', h') --> A2 texel fetch <--> texture memory
//     --> A3 shade --> sink
//
// Domain (light_unit.domain) decides what L2 interpolates (DATAPATH.md
// section 7). Vectors: L1 rotates, L2 interpolates l' and h' (and
// renormalizes them), A1 converts them to angles per fragment. Angles
// (Ikedo): L1 rotates and converts every vertex's l' and h' to angles (six
// A1 units behind the rotator), L2 interpolates theta and phi directly
// (bm_l2_angles, with the phi wrap), and the A1 stage has nothing left to do
// but keep its configured latency. L1's rotator is the shared one (three
// rotators, bm_l1_rotate_shared) when L1Ii >= 2, the full-rate one
// otherwise.
//
// Every stage but A2 is a fixed-latency unit with its ready_i tied high
// beside a bm_padded_stage: the timing shell bm_credit_stage (TIMING.md
// section 3) and a delay line that pads the unit's latency up to the stage's
// configured one (microarchitecture.<stage>.latency), so the pipe has exactly
// the timing the TLM model evaluates; a configured latency below the unit's
// is an elaboration error. A2 is its own shell around the memory port
// (bm_a2_fetch, section 4). On each link one concatenation packs a unit's
// results into its stage's data and one unpacks the stage's output for the
// next unit.
//
// L1 takes a whole triangle (the frame and the world l, h of its three
// vertices) per item and leaves its set-up (l', h' per vertex) in a FIFO of
// L1Depth entries. L2 accepts a fragment only while the set-up at the head
// of that FIFO is valid (the set-up of the fragment's triangle, because
// triangles and fragments arrive in the same order); the fragment that has
// last_i set pops the set-up as it enters L2 (TIMING.md:
// p[L1][t] = a[L2][last fragment of t]). Hence frag_ready_o is L2's ready
// and the set-up's valid, both registered.
//
// Programmable state (bm_state; rtl/REGISTERS.md, TIMING.md section 10):
// the material and the power table are StateBuffers copies that the host
// writes through the configuration port (cfg_*, PULP stream order; write
// rate TableWriteRate table entries per write; sticky cfg_error_o). A
// fragment takes the active copy as it enters L2 and carries its index with
// its other fields to A3, which takes the copy's material on its accept and
// reads the copy's power table StateReadOffset cycles later (A3 never stalls
// inside the pipe). bm_state counts each copy's fragments between those two
// points; the port is ready only while the copy it writes has none, so no
// write changes the state of a fragment in flight and no fragment waits for
// the port: with no writes the pipe's timing is the fixed-state pipe's.
//
// The pixel (x, y) rides with the fragment to the sink, for the ROP, with
// four saturation flags: l2 (L2's interpolation), renorm, a3 (a dot product)
// and clipped (the output code), the per-fragment events of the datapath's
// counters. L1's per-vertex flags are not carried (the set-up is shared by
// a triangle's fragments).
//
// Field order of the flat buses (Yosys 0.23 takes no unpacked-array ports):
// as bm_l1_rotate (tangent_i ... half_i) and bm_l2_interpolate (w1_i, w2_i).
module bm_pipe #(
  // host
  parameter int unsigned FrameBits        = bm_pkg::DefaultFrameBits,
  parameter int unsigned VectorBits       = bm_pkg::DefaultVectorBits,
  parameter int unsigned BaryFracBits     = bm_pkg::DefaultBaryFracBits,
  parameter int unsigned CoefFracBits     = bm_pkg::DefaultCoefFracBits,
  parameter int unsigned TexelThetaBits   = bm_pkg::DefaultTexelThetaBits,
  parameter int unsigned TexelPhiBits     = bm_pkg::DefaultTexelPhiBits,
  parameter int unsigned TexelBytes       = bm_pkg::DefaultTexelBytes,
  parameter int unsigned CoordBits        = 16,
  parameter int unsigned AddrBits         = 32,
  parameter int unsigned TexelVectorBits  = bm_pkg::DefaultTexelVectorBits,  // filtering
  parameter int unsigned UvFracBits       = bm_pkg::DefaultUvFracBits,
  parameter int unsigned LodFracBits      = bm_pkg::DefaultLodFracBits,
  parameter int unsigned MaxLevels        = 16,  // mip levels of a texture below 65536
  // light_unit
  parameter int unsigned VertexBits       = bm_pkg::DefaultVertexBits,
  parameter int unsigned VertexRounding   = bm_pkg::DefaultVertexRounding,
  parameter int unsigned InterpBits       = bm_pkg::DefaultInterpBits,
  parameter int unsigned InterpRounding   = bm_pkg::DefaultInterpRounding,
  parameter int unsigned Renormalize      = bm_pkg::RenormOff,
  parameter int unsigned Domain           = bm_pkg::DefaultDomain,  // DomainVector | DomainAngle
  parameter int unsigned RenormAddrBits   = bm_pkg::DefaultRenormAddrBits,
  parameter int unsigned RenormEntryBits  = bm_pkg::DefaultRenormEntryBits,
  parameter int unsigned RenormRounding   = bm_pkg::DefaultRenormRounding,
  // angular_unit
  parameter int unsigned AngleBits        = bm_pkg::DefaultAngleBits,
  parameter int unsigned CordicIterations = bm_pkg::DefaultCordicIterations,
  parameter int unsigned CordicFracBits   = bm_pkg::DefaultCordicFracBits,
  parameter int unsigned CordicGuardBits  = bm_pkg::DefaultCordicGuardBits,
  parameter int unsigned CordicRounding   = bm_pkg::DefaultCordicRounding,
  parameter int unsigned CosAddrBits      = bm_pkg::DefaultCosAddrBits,
  parameter int unsigned CosEntryBits     = bm_pkg::DefaultCosEntryBits,
  parameter int unsigned ShadeFracBits    = bm_pkg::DefaultShadeFracBits,
  parameter int unsigned ShadeRounding    = bm_pkg::DefaultShadeRounding,
  parameter int unsigned SpecAddrBits     = bm_pkg::DefaultSpecAddrBits,
  parameter int unsigned SpecEntryBits    = bm_pkg::DefaultSpecEntryBits,
  parameter int unsigned OutputBits       = bm_pkg::DefaultOutputBits,
  parameter int unsigned OutputRounding   = bm_pkg::DefaultOutputRounding,
  parameter int unsigned Sampler          = bm_pkg::DefaultSampler,  // SamplerNearest ...
  // microarchitecture
  parameter int unsigned L1Latency        = bm_pkg::DefaultL1Latency,
  parameter int unsigned L1Ii             = bm_pkg::DefaultL1Ii,
  parameter int unsigned L1Depth          = bm_pkg::DefaultL1Depth,
  parameter int unsigned L2Latency        = bm_pkg::DefaultL2StageLatency,
  parameter int unsigned L2Ii             = bm_pkg::DefaultL2Ii,
  parameter int unsigned L2Depth          = bm_pkg::DefaultL2Depth,
  parameter int unsigned A1Latency        = bm_pkg::DefaultA1StageLatency,
  parameter int unsigned A1Ii             = bm_pkg::DefaultA1Ii,
  parameter int unsigned A1Depth          = bm_pkg::DefaultA1Depth,
  parameter int unsigned A2Depth          = bm_pkg::DefaultA2Depth,
  parameter int unsigned A3Latency        = bm_pkg::DefaultA3StageLatency,
  parameter int unsigned A3Ii             = bm_pkg::DefaultA3Ii,
  parameter int unsigned A3Depth          = bm_pkg::DefaultA3Depth,
  parameter int unsigned StateBuffers     = bm_pkg::DefaultStateBuffers,    // 1 or 2
  parameter int unsigned TableWriteRate   = bm_pkg::DefaultTableWriteRate,  // entries per write
  // tables
  parameter              AtanFile         = "bm_atan.memh",
  parameter              GainFile         = "bm_gain.memh",
  parameter              CosFile          = "bm_cos.memh",
  parameter              SpecFile         = "bm_spec.memh",
  parameter              RsqrtFile        = "bm_rsqrt.memh",
  // The configuration port's widths (a port range that names the package
  // makes Verilator 5.006 report every package constant left unused).
  localparam int unsigned CfgAddrBits     = bm_pkg::CfgAddrBits,
  localparam int unsigned CfgDataBits     = bm_pkg::CfgDataBits
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  // triangles
  input  logic                        tri_valid_i,
  output logic                        tri_ready_o,
  input  logic [9*FrameBits-1:0]      tangent_i,
  input  logic [9*FrameBits-1:0]      bitangent_i,
  input  logic [9*FrameBits-1:0]      normal_i,
  input  logic [9*VectorBits-1:0]     light_i,
  input  logic [9*VectorBits-1:0]     half_i,
  // fragments
  input  logic                        frag_valid_i,
  output logic                        frag_ready_o,
  input  logic [BaryFracBits:0]       w1_i,
  input  logic [BaryFracBits:0]       w2_i,
  input  logic [CoordBits-1:0]        texel_i_i,
  input  logic [CoordBits-1:0]        texel_j_i,
  input  logic [UvFracBits:0]         u_i,    // filtering: u0.U (1 when clamped at the edge)
  input  logic [UvFracBits:0]         v_i,
  input  logic [LodFracBits+3:0]      lod_i,  // u4.Lambda
  input  logic [CoordBits-1:0]        x_i,
  input  logic [CoordBits-1:0]        y_i,
  input  logic                        last_i,
  // configuration port (bm_state)
  input  logic                        cfg_valid_i,
  output logic                        cfg_ready_o,
  input  logic [CfgAddrBits-1:0]      cfg_addr_i,
  input  logic [CfgDataBits-1:0]      cfg_data_i,
  output logic [3:0]                  cfg_error_o,  // sticky until reset
  // constant over a frame
  input  logic [CoordBits-1:0]        tex_width_i,
  input  logic [CoordBits-1:0]        tex_height_i,   // filtering: level 0's height,
  input  logic [4:0]                  tex_levels_i,   // the mip levels,
  input  logic                        tex_wrap_i,     // the edge mode (1: wrap, 0: clamp)
  input  logic [MaxLevels*AddrBits-1:0] tex_base_i,   // and each level's byte address
  // texture memory
  output logic                        req_valid_o,
  input  logic                        req_ready_i,
  output logic [AddrBits-1:0]         req_addr_o,
  input  logic                        resp_valid_i,
  output logic                        resp_ready_o,
  input  logic [8*TexelBytes-1:0]     resp_data_i,
  // shaded fragments
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output logic [OutputBits-1:0]       code_o,
  output logic [CoordBits-1:0]        x_o,
  output logic [CoordBits-1:0]        y_o,
  output logic [3:0]                  flags_o,  // {l2, renorm, a3, clipped}
  // Observation: the stages that accept an item on this cycle (TIMING.md's
  // stamps), {sink, A3, A2, A1, L2, L1}; L1's item is a triangle, the
  // others' a fragment. No function; the regression compares every stage's
  // accept cycles with the TLM model's.
  output logic [5:0]                  accept_o
);

  // What each stage's unit is, and its own latency (model::rtl_unit_latencies
  // says the same); each stage pads its unit up to the configured latency.
  //   L1  the shared rotator (bm_l1_rotate_shared: three rotators, one
  //       triangle every second cycle) when L1Ii >= 2, else the full-rate
  //       one (bm_l1_rotate); in the angle domain followed by six A1
  //       conversions, one per vertex and vector (DATAPATH.md section 7: A1
  //       runs once per vertex), so the set-up holds angles
  //   L2  vectors: bm_l2_interpolate [+ bm_renormalize]; angles: bm_l2_angles
  //   A1  vectors: l' and h' to angles; angles: nothing left to do, the
  //       stage is a plain delay of A1Latency (the TLM's timing is the
  //       parameter set's in either domain)
  localparam bit          Angle    = Domain == bm_pkg::DomainAngle;
  localparam bit          SharedL1 = L1Ii >= 2;
  localparam int unsigned RenormUnitLatency =
      Renormalize == bm_pkg::RenormOff   ? 0 :
      Renormalize == bm_pkg::RenormTable ? bm_pkg::RenormTableLatency :
                                           bm_pkg::RenormNewtonLatency;
  localparam int unsigned ConvertLatency = 2 * CordicIterations + bm_pkg::A1FixedStages;
  localparam int unsigned RotateLatency  = SharedL1 ? bm_pkg::L1SharedLatency : bm_pkg::L1Latency;
  localparam int unsigned L1UnitLatency  = RotateLatency + (Angle ? ConvertLatency : 0);
  localparam int unsigned L2UnitLatency  = bm_pkg::L2Latency + (Angle ? 0 : RenormUnitLatency);
  localparam int unsigned A1UnitLatency  = Angle ? 0 : ConvertLatency;
  localparam int unsigned A3UnitLatency  = bm_pkg::A3Latency;

  localparam int unsigned RotatedWidth = 9 * VertexBits;        // l' (or h') of three vertices
  localparam int unsigned VertexAnglesWidth = 3 * AngleBits;    // theta (or phi) of three vertices
  // The set-up: l', h' of the three vertices, as vectors or as angles.
  localparam int unsigned SetupWidth = Angle ? 4 * VertexAnglesWidth : 2 * RotatedWidth;
  localparam int unsigned PixelWidth = 2 * CoordBits;         // x, y
  // The texel's fields: column and row (nearest), or u, v and lambda (filtering).
  localparam bit          Filter     = Sampler != bm_pkg::SamplerNearest;
  localparam int unsigned FilterWidth = 2 * (UvFracBits + 1) + LodFracBits + 4;
  localparam int unsigned TexelWidth = Filter ? FilterWidth : 2 * CoordBits;
  localparam int unsigned VecWidth   = 3 * InterpBits;
  localparam int unsigned FragUserWidth = 1 + TexelWidth + PixelWidth;  // state copy, texel, pixel
  localparam int unsigned AnglesWidth = 4 * AngleBits;        // theta, phi of l' and h'
  localparam int unsigned A1Width    = AnglesWidth + 2 + FragUserWidth;
  // L2's result: the vectors (A1 converts them) or already the angles.
  localparam int unsigned L2Width    = Angle ? A1Width : 2 * VecWidth + 2 + FragUserWidth;
  localparam int unsigned A2UserWidth = AnglesWidth + 2 + 1 + PixelWidth;
  localparam int unsigned A3Width    = OutputBits + 4 + PixelWidth;
  // Fragments that can be between L2's accept and A3's table read: the
  // credits of the stages up to A3.
  localparam int unsigned StateFragments = L2Depth + A1Depth + A2Depth + A3Depth;
  localparam int unsigned TableRateWidth = $clog2(TableWriteRate + 1);

  // ================================================================ state
  // Driven by bm_state (below A3): the copy entering fragments take, the
  // material of the copy of the fragment A3 accepts, the power-table writes.
  logic                                    frag_copy;
  logic [CoefFracBits:0]                   state_ambient, state_specular;
  logic                                    table_we, table_copy;
  logic [SpecAddrBits:0]                   table_index;
  logic [TableWriteRate*SpecEntryBits-1:0] table_data;
  logic [TableRateWidth-1:0]               table_count;

  // ================================================================ L1
  logic                    l1_issue, l1_unit_valid;
  logic                    l1_rotated_valid;
  logic [RotatedWidth-1:0] l1_light, l1_half;
  logic [SetupWidth-1:0]   l1_unit_data;
  logic                    setup_valid, setup_pop;
  logic [SetupWidth-1:0]   setup_data;
  logic                    unused_l1_ready;
  logic [2:0]              unused_l1_saturated;
  logic                    unused_l1_user;

  bm_padded_stage #(
    .Width      (SetupWidth),
    .Latency    (L1Latency),
    .UnitLatency(L1UnitLatency),
    .Ii         (L1Ii),
    .Depth      (L1Depth)
  ) u_l1_stage (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .valid_i     (tri_valid_i),
    .ready_o     (tri_ready_o),
    .issue_o     (l1_issue),
    .unit_valid_i(l1_unit_valid),
    .unit_data_i (l1_unit_data),
    .valid_o     (setup_valid),
    .ready_i     (setup_pop),
    .data_o      (setup_data)
  );

  if (SharedL1) begin : g_l1_shared
    bm_l1_rotate_shared #(
      .FrameBits     (FrameBits),
      .VectorBits    (VectorBits),
      .VertexBits    (VertexBits),
      .VertexRounding(VertexRounding),
      .UserWidth     (1)
    ) u_l1 (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .valid_i    (l1_issue),
      .ready_o    (unused_l1_ready),
      .tangent_i  (tangent_i),
      .bitangent_i(bitangent_i),
      .normal_i   (normal_i),
      .light_i    (light_i),
      .half_i     (half_i),
      .user_i     (1'b0),
      .valid_o    (l1_rotated_valid),
      .ready_i    (1'b1),
      .light_o    (l1_light),
      .half_o     (l1_half),
      .saturated_o(unused_l1_saturated),
      .user_o     (unused_l1_user)
    );
  end else begin : g_l1_full
    bm_l1_rotate #(
      .FrameBits     (FrameBits),
      .VectorBits    (VectorBits),
      .VertexBits    (VertexBits),
      .VertexRounding(VertexRounding),
      .UserWidth     (1)
    ) u_l1 (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .valid_i    (l1_issue),
      .ready_o    (unused_l1_ready),
      .tangent_i  (tangent_i),
      .bitangent_i(bitangent_i),
      .normal_i   (normal_i),
      .light_i    (light_i),
      .half_i     (half_i),
      .user_i     (1'b0),
      .valid_o    (l1_rotated_valid),
      .ready_i    (1'b1),
      .light_o    (l1_light),
      .half_o     (l1_half),
      .saturated_o(unused_l1_saturated),
      .user_o     (unused_l1_user)
    );
  end

  if (Angle) begin : g_l1_angles
    // Vector j of the six: l'_j for j < 3, h'_(j-3) otherwise; component c
    // of vertex k is [(3k + c) V +: V] of l1_light and l1_half alike.
    logic [2*RotatedWidth-1:0]      rotated;
    logic [5:0]                     convert_valid;
    logic [2*VertexAnglesWidth-1:0] convert_theta, convert_phi;
    assign rotated = {l1_half, l1_light};
    for (genvar j = 0; j < 6; j++) begin : g_convert
      logic unused_ready, unused_user;
      bm_a1_to_angles #(
        .InBits          (VertexBits),
        .AngleBits       (AngleBits),
        .CordicIterations(CordicIterations),
        .CordicFracBits  (CordicFracBits),
        .CordicGuardBits (CordicGuardBits),
        .CordicRounding  (CordicRounding),
        .UserWidth       (1),
        .AtanFile        (AtanFile),
        .GainFile        (GainFile)
      ) u_convert (
        .clk_i  (clk_i),
        .rst_ni (rst_ni),
        .valid_i(l1_rotated_valid),
        .ready_o(unused_ready),
        .x_i    (rotated[(3*j + 0)*VertexBits +: VertexBits]),
        .y_i    (rotated[(3*j + 1)*VertexBits +: VertexBits]),
        .z_i    (rotated[(3*j + 2)*VertexBits +: VertexBits]),
        .user_i (1'b0),
        .valid_o(convert_valid[j]),
        .ready_i(1'b1),
        .theta_o(convert_theta[j*AngleBits +: AngleBits]),
        .phi_o  (convert_phi[j*AngleBits +: AngleBits]),
        .user_o (unused_user)
      );
    end
    // The six conversions run in lockstep (asserted below).
    logic unused_convert_valid;
    assign unused_convert_valid = ^convert_valid[5:1];
    assign l1_unit_valid = convert_valid[0];
    assign l1_unit_data  = {convert_theta[0 +: VertexAnglesWidth],
                            convert_phi[0 +: VertexAnglesWidth],
                            convert_theta[VertexAnglesWidth +: VertexAnglesWidth],
                            convert_phi[VertexAnglesWidth +: VertexAnglesWidth]};
`ifndef SYNTHESIS
    assert property (@(posedge clk_i) disable iff (!rst_ni) convert_valid == {6{convert_valid[0]}})
      else $error("bm_pipe: the per-vertex A1 conversions fell out of step");
`endif
  end else begin : g_l1_vectors
    assign l1_unit_valid = l1_rotated_valid;
    assign l1_unit_data  = {l1_light, l1_half};
  end

  // ================================================================ L2
  logic                  l2_valid_in, l2_ready, l2_issue;
  logic                  l2_unit_valid;
  logic [L2Width-1:0]    l2_unit_data;
  logic                  l2_valid, l2_pop;
  logic [L2Width-1:0]    l2_data;
  logic [TexelWidth+PixelWidth-1:0] frag_user;
  logic [FragUserWidth-1:0] l2_user;

  assign l2_valid_in  = frag_valid_i & setup_valid;
  assign frag_ready_o = l2_ready & setup_valid;
  assign setup_pop    = l2_issue & last_i;
  if (Filter) begin : g_filter_fields
    assign frag_user = {u_i, v_i, lod_i, x_i, y_i};
    logic unused_texel;
    assign unused_texel = ^{texel_i_i, texel_j_i};
  end else begin : g_texel_fields
    assign frag_user = {texel_i_i, texel_j_i, x_i, y_i};
    logic unused_filter;
    assign unused_filter = ^{u_i, v_i, lod_i};
  end
  assign l2_user      = {frag_copy, frag_user};

  bm_padded_stage #(
    .Width      (L2Width),
    .Latency    (L2Latency),
    .UnitLatency(L2UnitLatency),
    .Ii         (L2Ii),
    .Depth      (L2Depth)
  ) u_l2_stage (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .valid_i     (l2_valid_in),
    .ready_o     (l2_ready),
    .issue_o     (l2_issue),
    .unit_valid_i(l2_unit_valid),
    .unit_data_i (l2_unit_data),
    .valid_o     (l2_valid),
    .ready_i     (l2_pop),
    .data_o      (l2_data)
  );

  if (Angle) begin : g_l2_angles
    logic [VertexAnglesWidth-1:0] setup_light_theta, setup_light_phi;
    logic [VertexAnglesWidth-1:0] setup_half_theta, setup_half_phi;
    logic [AngleBits+1:0]         light_theta, half_theta;
    logic [AngleBits-1:0]         light_phi, half_phi;
    logic [FragUserWidth-1:0]     angles_user;
    logic                         unused_ready;
    logic [3:0]                   unused_theta_high;

    assign {setup_light_theta, setup_light_phi, setup_half_theta, setup_half_phi} = setup_data;

    bm_l2_angles #(
      .BaryFracBits  (BaryFracBits),
      .AngleBits     (AngleBits),
      .InterpRounding(InterpRounding),
      .UserWidth     (FragUserWidth)
    ) u_l2 (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .valid_i      (l2_issue),
      .ready_o      (unused_ready),
      .light_theta_i(setup_light_theta),
      .light_phi_i  (setup_light_phi),
      .half_theta_i (setup_half_theta),
      .half_phi_i   (setup_half_phi),
      .w1_i         (w1_i),
      .w2_i         (w2_i),
      .user_i       (l2_user),
      .valid_o      (l2_unit_valid),
      .ready_i      (1'b1),
      .light_theta_o(light_theta),
      .light_phi_o  (light_phi),
      .half_theta_o (half_theta),
      .half_phi_o   (half_phi),
      .user_o       (angles_user)
    );

    // A3 reads theta modulo 2^A (cos(wrap_A(theta_n -+ theta_v)); see
    // bm_l2_angles' header), so the low A bits are all it needs. No L2 or
    // renormalization saturation exists in this domain: both flags are 0.
    assign unused_theta_high = {light_theta[AngleBits +: 2], half_theta[AngleBits +: 2]};
    assign l2_unit_data = {light_theta[AngleBits-1:0], light_phi, half_theta[AngleBits-1:0],
                           half_phi, 2'b00, angles_user};
  end else begin : g_l2_vectors
    logic [RotatedWidth-1:0]  setup_light, setup_half;
    logic [FragUserWidth-1:0] interp_user, renorm_user;
    logic                     interp_valid, interp_saturated;
    logic [VecWidth-1:0]      interp_light, interp_half;
    logic                     renorm_saturated, renorm_l2_saturated;
    logic [VecWidth-1:0]      renorm_light, renorm_half;
    logic                     unused_interp_ready;

    assign {setup_light, setup_half} = setup_data;

    bm_l2_interpolate #(
      .BaryFracBits  (BaryFracBits),
      .VertexBits    (VertexBits),
      .InterpBits    (InterpBits),
      .InterpRounding(InterpRounding),
      .UserWidth     (FragUserWidth)
    ) u_l2 (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .valid_i    (l2_issue),
      .ready_o    (unused_interp_ready),
      .light_i    (setup_light),
      .half_i     (setup_half),
      .w1_i       (w1_i),
      .w2_i       (w2_i),
      .user_i     (l2_user),
      .valid_o    (interp_valid),
      .ready_i    (1'b1),
      .light_o    (interp_light),
      .half_o     (interp_half),
      .saturated_o(interp_saturated),
      .user_o     (interp_user)
    );

    if (Renormalize == bm_pkg::RenormOff) begin : g_no_renormalize
      assign l2_unit_valid       = interp_valid;
      assign renorm_light        = interp_light;
      assign renorm_half         = interp_half;
      assign renorm_saturated    = 1'b0;
      assign renorm_l2_saturated = interp_saturated;
      assign renorm_user         = interp_user;
    end else begin : g_renormalize
      logic unused_renorm_ready;
      bm_renormalize #(
        .InterpBits     (InterpBits),
        .RenormAddrBits (RenormAddrBits),
        .RenormEntryBits(RenormEntryBits),
        .RenormRounding (RenormRounding),
        .Newton         (Renormalize == bm_pkg::RenormNewton),
        .UserWidth      (1 + FragUserWidth),
        .RsqrtFile      (RsqrtFile)
      ) u_renormalize (
        .clk_i      (clk_i),
        .rst_ni     (rst_ni),
        .valid_i    (interp_valid),
        .ready_o    (unused_renorm_ready),
        .light_i    (interp_light),
        .half_i     (interp_half),
        .user_i     ({interp_saturated, interp_user}),
        .valid_o    (l2_unit_valid),
        .ready_i    (1'b1),
        .light_o    (renorm_light),
        .half_o     (renorm_half),
        .saturated_o(renorm_saturated),
        .user_o     ({renorm_l2_saturated, renorm_user})
      );
    end

    assign l2_unit_data = {renorm_light, renorm_half, renorm_l2_saturated, renorm_saturated,
                           renorm_user};
  end

  // ================================================================ A1
  logic                 a1_ready, a1_issue;
  logic                 a1_unit_valid;
  logic [A1Width-1:0]   a1_unit_data;
  logic                 a1_valid, a1_pop;
  logic [A1Width-1:0]   a1_data;

  assign l2_pop = l2_valid & a1_ready;

  bm_padded_stage #(
    .Width      (A1Width),
    .Latency    (A1Latency),
    .UnitLatency(A1UnitLatency),
    .Ii         (A1Ii),
    .Depth      (A1Depth)
  ) u_a1_stage (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .valid_i     (l2_valid),
    .ready_o     (a1_ready),
    .issue_o     (a1_issue),
    .unit_valid_i(a1_unit_valid),
    .unit_data_i (a1_unit_data),
    .valid_o     (a1_valid),
    .ready_i     (a1_pop),
    .data_o      (a1_data)
  );

  if (Angle) begin : g_a1_delay
    // L2 gave the angles: the unit is wires, the stage's delay line all of it.
    assign a1_unit_valid = a1_issue;
    assign a1_unit_data  = l2_data;
  end else begin : g_a1_convert
    logic [VecWidth-1:0]      a1_in_light, a1_in_half;
    logic [1:0]               a1_in_flags;
    logic [FragUserWidth-1:0] a1_in_user, a1_light_user;
    logic                     a1_half_valid;
    logic [AngleBits-1:0]     a1_light_theta, a1_light_phi, a1_half_theta, a1_half_phi;
    logic [1:0]               a1_light_flags;
    logic                     unused_a1_light_ready, unused_a1_half_ready;
    logic                     unused_a1_half_user;

    assign {a1_in_light, a1_in_half, a1_in_flags, a1_in_user} = l2_data;

    bm_a1_to_angles #(
      .InBits          (InterpBits),
      .AngleBits       (AngleBits),
      .CordicIterations(CordicIterations),
      .CordicFracBits  (CordicFracBits),
      .CordicGuardBits (CordicGuardBits),
      .CordicRounding  (CordicRounding),
      .UserWidth       (2 + FragUserWidth),
      .AtanFile        (AtanFile),
      .GainFile        (GainFile)
    ) u_a1_light (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(a1_issue),
      .ready_o(unused_a1_light_ready),
      .x_i    (a1_in_light[0*InterpBits +: InterpBits]),
      .y_i    (a1_in_light[1*InterpBits +: InterpBits]),
      .z_i    (a1_in_light[2*InterpBits +: InterpBits]),
      .user_i ({a1_in_flags, a1_in_user}),
      .valid_o(a1_unit_valid),
      .ready_i(1'b1),
      .theta_o(a1_light_theta),
      .phi_o  (a1_light_phi),
      .user_o ({a1_light_flags, a1_light_user})
    );

    bm_a1_to_angles #(
      .InBits          (InterpBits),
      .AngleBits       (AngleBits),
      .CordicIterations(CordicIterations),
      .CordicFracBits  (CordicFracBits),
      .CordicGuardBits (CordicGuardBits),
      .CordicRounding  (CordicRounding),
      .UserWidth       (1),
      .AtanFile        (AtanFile),
      .GainFile        (GainFile)
    ) u_a1_half (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(a1_issue),
      .ready_o(unused_a1_half_ready),
      .x_i    (a1_in_half[0*InterpBits +: InterpBits]),
      .y_i    (a1_in_half[1*InterpBits +: InterpBits]),
      .z_i    (a1_in_half[2*InterpBits +: InterpBits]),
      .user_i (1'b0),
      .valid_o(a1_half_valid),
      .ready_i(1'b1),
      .theta_o(a1_half_theta),
      .phi_o  (a1_half_phi),
      .user_o (unused_a1_half_user)
    );

    assign a1_unit_data = {a1_light_theta, a1_light_phi, a1_half_theta, a1_half_phi,
                           a1_light_flags, a1_light_user};
`ifndef SYNTHESIS
    assert property (@(posedge clk_i) disable iff (!rst_ni) a1_unit_valid == a1_half_valid)
      else $error("bm_pipe: the A1 units of l' and h' fell out of step");
`endif
  end

  // ================================================================ A2
  // Nearest: one angular texel per fragment (bm_a2_fetch). Bilinear and
  // trilinear: the footprint's vector texels, blended and converted
  // (bm_a2_filter, DATAPATH.md section 5a).
  logic [AnglesWidth-1:0] a2_in_angles;
  logic [1:0]             a2_in_flags;
  logic                   a2_in_copy;
  logic [TexelWidth-1:0]  a2_in_texel;
  logic [PixelWidth-1:0]  a2_in_pixel;
  logic                   a2_ready, a2_valid, a2_pop;
  logic [AngleBits-1:0]   a2_normal_theta, a2_normal_phi;
  logic [A2UserWidth-1:0] a2_user;

  assign {a2_in_angles, a2_in_flags, a2_in_copy, a2_in_texel, a2_in_pixel} = a1_data;
  assign a1_pop = a1_valid & a2_ready;

  if (Filter) begin : g_a2_filter
    logic [UvFracBits:0]    a2_in_u, a2_in_v;
    logic [LodFracBits+3:0] a2_in_lod;
    assign {a2_in_u, a2_in_v, a2_in_lod} = a2_in_texel;

    bm_a2_filter #(
      .CoordBits       (CoordBits),
      .AddrBits        (AddrBits),
      .TexelBytes      (TexelBytes),
      .LevelBits       (5),
      .MaxLevels       (MaxLevels),
      .TexelVectorBits (TexelVectorBits),
      .UvFracBits      (UvFracBits),
      .LodFracBits     (LodFracBits),
      .Trilinear       (Sampler == bm_pkg::SamplerTrilinear),
      .AngleBits       (AngleBits),
      .CordicIterations(CordicIterations),
      .CordicFracBits  (CordicFracBits),
      .CordicGuardBits (CordicGuardBits),
      .CordicRounding  (CordicRounding),
      .Depth           (A2Depth),
      .UserWidth       (A2UserWidth),
      .AtanFile        (AtanFile),
      .GainFile        (GainFile)
    ) u_a2 (
      .clk_i         (clk_i),
      .rst_ni        (rst_ni),
      .valid_i       (a1_valid),
      .ready_o       (a2_ready),
      .u_i           (a2_in_u),
      .v_i           (a2_in_v),
      .lod_i         (a2_in_lod),
      .user_i        ({a2_in_angles, a2_in_flags, a2_in_copy, a2_in_pixel}),
      .tex_width_i   (tex_width_i),
      .tex_height_i  (tex_height_i),
      .tex_levels_i  (tex_levels_i),
      .tex_wrap_i    (tex_wrap_i),
      .tex_base_i    (tex_base_i),
      .req_valid_o   (req_valid_o),
      .req_ready_i   (req_ready_i),
      .req_addr_o    (req_addr_o),
      .resp_valid_i  (resp_valid_i),
      .resp_ready_o  (resp_ready_o),
      .resp_data_i   (resp_data_i),
      .valid_o       (a2_valid),
      .ready_i       (a2_pop),
      .normal_theta_o(a2_normal_theta),
      .normal_phi_o  (a2_normal_phi),
      .user_o        (a2_user)
    );
  end else begin : g_a2_fetch
    logic [CoordBits-1:0] a2_in_texel_i, a2_in_texel_j;
    assign {a2_in_texel_i, a2_in_texel_j} = a2_in_texel;
    // The mip chain's description is the filter's.
    logic unused_mips;
    assign unused_mips = ^{tex_height_i, tex_levels_i, tex_wrap_i, tex_base_i};

    bm_a2_fetch #(
      .CoordBits     (CoordBits),
      .AddrBits      (AddrBits),
      .TexelBytes    (TexelBytes),
      .TexelThetaBits(TexelThetaBits),
      .TexelPhiBits  (TexelPhiBits),
      .AngleBits     (AngleBits),
      .Depth         (A2Depth),
      .UserWidth     (A2UserWidth)
    ) u_a2 (
      .clk_i         (clk_i),
      .rst_ni        (rst_ni),
      .valid_i       (a1_valid),
      .ready_o       (a2_ready),
      .texel_i_i     (a2_in_texel_i),
      .texel_j_i     (a2_in_texel_j),
      .user_i        ({a2_in_angles, a2_in_flags, a2_in_copy, a2_in_pixel}),
      .tex_width_i   (tex_width_i),
      .req_valid_o   (req_valid_o),
      .req_ready_i   (req_ready_i),
      .req_addr_o    (req_addr_o),
      .resp_valid_i  (resp_valid_i),
      .resp_ready_o  (resp_ready_o),
      .resp_data_i   (resp_data_i),
      .valid_o       (a2_valid),
      .ready_i       (a2_pop),
      .normal_theta_o(a2_normal_theta),
      .normal_phi_o  (a2_normal_phi),
      .user_o        (a2_user)
    );
  end

  // ================================================================ A3
  logic [AngleBits-1:0]  a3_light_theta, a3_light_phi, a3_half_theta, a3_half_phi;
  logic [1:0]            a3_in_flags, a3_unit_flags;
  logic                  a3_in_copy;
  logic [PixelWidth-1:0] a3_in_pixel, a3_unit_pixel;
  logic                  a3_ready, a3_issue;
  logic [A3Width-1:0]    a3_unit_data, a3_data;
  logic                  a3_unit_valid, a3_dot_saturated, a3_clipped;
  logic [OutputBits-1:0] a3_code;
  logic                  unused_a3_ready;
  logic signed [ShadeFracBits+1:0] unused_a3_dot_l, unused_a3_dot_h;
  logic [SpecEntryBits-1:0]        unused_a3_power;

  assign {a3_light_theta, a3_light_phi, a3_half_theta, a3_half_phi, a3_in_flags, a3_in_copy,
          a3_in_pixel} = a2_user;
  assign a2_pop = a2_valid & a3_ready;

  bm_padded_stage #(
    .Width      (A3Width),
    .Latency    (A3Latency),
    .UnitLatency(A3UnitLatency),
    .Ii         (A3Ii),
    .Depth      (A3Depth)
  ) u_a3_stage (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .valid_i     (a2_valid),
    .ready_o     (a3_ready),
    .issue_o     (a3_issue),
    .unit_valid_i(a3_unit_valid),
    .unit_data_i (a3_unit_data),
    .valid_o     (out_valid_o),
    .ready_i     (out_ready_i),
    .data_o      (a3_data)
  );

  bm_a3_shade #(
    .AngleBits     (AngleBits),
    .CosAddrBits   (CosAddrBits),
    .CosEntryBits  (CosEntryBits),
    .ShadeFracBits (ShadeFracBits),
    .ShadeRounding (ShadeRounding),
    .SpecAddrBits  (SpecAddrBits),
    .SpecEntryBits (SpecEntryBits),
    .OutputBits    (OutputBits),
    .OutputRounding(OutputRounding),
    .CoefFracBits  (CoefFracBits),
    .TableWritePort(1'b1),
    .StateBuffers  (StateBuffers),
    .TableWriteRate(TableWriteRate),
    .UserWidth     (2 + PixelWidth),
    .ExposeTerms   (1'b0),
    .CosFile       (CosFile),
    .SpecFile      (SpecFile)
  ) u_a3 (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .valid_i        (a3_issue),
    .ready_o        (unused_a3_ready),
    .normal_theta_i (a2_normal_theta),
    .normal_phi_i   (a2_normal_phi),
    .light_theta_i  (a3_light_theta),
    .light_phi_i    (a3_light_phi),
    .half_theta_i   (a3_half_theta),
    .half_phi_i     (a3_half_phi),
    .ambient_i      (state_ambient),
    .specular_i     (state_specular),
    .copy_i         (a3_in_copy),
    .user_i         ({a3_in_flags, a3_in_pixel}),
    .valid_o        (a3_unit_valid),
    .ready_i        (1'b1),
    .code_o         (a3_code),
    .dot_saturated_o(a3_dot_saturated),
    .clipped_o      (a3_clipped),
    .dot_l_o        (unused_a3_dot_l),
    .dot_h_o        (unused_a3_dot_h),
    .power_o        (unused_a3_power),
    .user_o         ({a3_unit_flags, a3_unit_pixel}),
    .we_i           (table_we),
    .wcopy_i        (table_copy),
    .windex_i       (table_index),
    .wdata_i        (table_data),
    .wcount_i       (table_count)
  );

  assign a3_unit_data = {a3_code, a3_unit_flags, a3_dot_saturated, a3_clipped, a3_unit_pixel};
  assign {code_o, flags_o, x_o, y_o} = a3_data;

  // ================================================================ state
  // A3's ready_i is tied high, so it reads the power table exactly
  // StateReadOffset cycles after it accepts a fragment.
  logic table_read_valid, table_read_copy;

  bm_delay_line #(
    .Width  (1),
    .Latency(bm_pkg::StateReadOffset)
  ) u_table_read (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(a3_issue),
    .data_i (a3_in_copy),
    .valid_o(table_read_valid),
    .data_o (table_read_copy)
  );

  bm_state #(
    .CoefFracBits  (CoefFracBits),
    .SpecAddrBits  (SpecAddrBits),
    .SpecEntryBits (SpecEntryBits),
    .StateBuffers  (StateBuffers),
    .TableWriteRate(TableWriteRate),
    .Triangles     (L1Depth),
    .Fragments     (StateFragments)
  ) u_state (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .cfg_valid_i    (cfg_valid_i),
    .cfg_ready_o    (cfg_ready_o),
    .cfg_addr_i     (cfg_addr_i),
    .cfg_data_i     (cfg_data_i),
    .cfg_error_o    (cfg_error_o),
    .tri_accept_i   (l1_issue),
    .setup_pop_i    (setup_pop),
    .frag_issue_i   (l2_issue),
    .frag_copy_o    (frag_copy),
    .read_valid_i   (table_read_valid),
    .read_copy_i    (table_read_copy),
    .material_copy_i(a3_in_copy),
    .ambient_o      (state_ambient),
    .specular_o     (state_specular),
    .table_we_o     (table_we),
    .table_copy_o   (table_copy),
    .table_index_o  (table_index),
    .table_data_o   (table_data),
    .table_count_o  (table_count)
  );

  assign accept_o = {out_valid_o & out_ready_i, a3_issue, a1_pop, a1_issue, l2_issue, l1_issue};

`ifndef SYNTHESIS
  initial begin
    if (Angle && RenormUnitLatency != 0) begin
      $fatal(1, "bm_pipe: renormalization must be off in the angle domain");
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      tri_valid_i && !tri_ready_o |=> tri_valid_i && $stable({tangent_i, bitangent_i, normal_i,
                                                             light_i, half_i}))
    else $error("bm_pipe: a triangle changed while stalled");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      frag_valid_i && !frag_ready_o |=> frag_valid_i && $stable({w1_i, w2_i, frag_user, last_i}))
    else $error("bm_pipe: a fragment changed while stalled");
`endif

endmodule
