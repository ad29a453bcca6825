// Shared constants of the bumpsim RTL. Generated from the parameter set's
// defaults (model/include/bm/model/params.hpp) and the RTL's codes and unit
// latencies (model/src/rtl_build.cpp) by bm_rtl_build --package; do not edit:
// tests/model/rtl_build_test.cpp fails when this file and the generator differ.
// A unit's parameters default to these values; every other parameter set is
// passed with a generated Verilator parameter file (-f).
package bm_pkg;

  // Rounding modes of DATAPATH.md section 0. They are plain integers, not an
  // enum, because Yosys 0.23 rejects enum-typed parameters.
  localparam int unsigned RoundTruncate           = 0;  // floor, SC_TRN
  localparam int unsigned RoundHalfUp             = 1;  // nearest, ties towards +inf, SC_RND
  localparam int unsigned RoundConvergent         = 2;  // nearest, ties to even, SC_RND_CONV

  // Renormalization in L2 (light_unit.renormalize).
  localparam int unsigned RenormOff               = 0;
  localparam int unsigned RenormTable             = 1;
  localparam int unsigned RenormNewton            = 2;

  // What L2 interpolates (light_unit.domain).
  localparam int unsigned DomainVector            = 0;
  localparam int unsigned DomainAngle             = 1;

  // The texel sampler (angular_unit.sampler): nearest reads one angular texel,
  // bilinear and trilinear blend vector texels (DATAPATH.md section 5a).
  localparam int unsigned SamplerNearest          = 0;
  localparam int unsigned SamplerBilinear         = 1;
  localparam int unsigned SamplerTrilinear        = 2;

  // host
  localparam int unsigned DefaultFrameBits        = 16;  // host.frame_bits (F)
  localparam int unsigned DefaultVectorBits       = 16;  // host.vector_bits (Vb)
  localparam int unsigned DefaultBaryFracBits     = 16;  // host.bary_frac_bits (W)
  localparam int unsigned DefaultCoefFracBits     = 10;  // host.coef_frac_bits (Q)
  localparam int unsigned DefaultTexelThetaBits   = 10;  // host.texel_theta_bits (T)
  localparam int unsigned DefaultTexelPhiBits     = 10;  // host.texel_phi_bits (P)
  localparam int unsigned DefaultTexelBytes       = 4;  // model::texel_bytes: T + P bits rounded up to 1, 2, 4 or 8 bytes
  localparam int unsigned DefaultTexelVectorBits  = 8;  // host.texel_vector_bits (V)
  localparam int unsigned DefaultUvFracBits       = 16;  // host.uv_frac_bits (U)
  localparam int unsigned DefaultLodFracBits      = 4;  // host.lod_frac_bits (Lambda)
  // light_unit
  localparam int unsigned DefaultVertexBits       = 16;  // light_unit.vertex_bits (V)
  localparam int unsigned DefaultVertexRounding   = RoundConvergent;  // light_unit.vertex_rounding
  localparam int unsigned DefaultInterpBits       = 18;  // light_unit.interp_bits (I): A1 input s2.(I-2)
  localparam int unsigned DefaultInterpRounding   = RoundConvergent;  // light_unit.interp_rounding
  localparam int unsigned DefaultDomain           = DomainVector;  // light_unit.domain
  localparam int unsigned DefaultRenormAddrBits   = 8;  // light_unit.renorm_addr_bits (a)
  localparam int unsigned DefaultRenormEntryBits  = 16;  // light_unit.renorm_entry_bits
  localparam int unsigned DefaultRenormRounding   = RoundConvergent;  // light_unit.renorm_rounding
  // angular_unit
  localparam int unsigned DefaultAngleBits        = 12;  // angular_unit.angle_bits (A)
  localparam int unsigned DefaultCordicIterations = 12;  // angular_unit.cordic_iterations (n)
  localparam int unsigned DefaultCordicFracBits   = 16;  // angular_unit.cordic_frac_bits (C)
  localparam int unsigned DefaultCordicGuardBits  = 4;  // angular_unit.cordic_guard_bits (G)
  localparam int unsigned DefaultCordicRounding   = RoundHalfUp;  // angular_unit.cordic_rounding
  localparam int unsigned DefaultCosAddrBits      = 10;  // angular_unit.cos_addr_bits
  localparam int unsigned DefaultCosEntryBits     = 12;  // angular_unit.cos_entry_bits (E)
  localparam int unsigned DefaultShadeFracBits    = 12;  // angular_unit.shade_frac_bits (S)
  localparam int unsigned DefaultShadeRounding    = RoundHalfUp;  // angular_unit.shade_rounding
  localparam int unsigned DefaultSpecAddrBits     = 8;  // angular_unit.spec_addr_bits
  localparam int unsigned DefaultSpecEntryBits    = 12;  // angular_unit.spec_entry_bits (Es)
  localparam int unsigned DefaultOutputBits       = 8;  // angular_unit.output_bits (B)
  localparam int unsigned DefaultOutputRounding   = RoundHalfUp;  // angular_unit.output_rounding
  localparam int unsigned DefaultSampler          = SamplerNearest;  // angular_unit.sampler

  // Unit latencies (cycles from acceptance to valid output without stalls).
  localparam int unsigned L1Latency               = 2;  // L1: the exact dot products, their narrowing
  localparam int unsigned L1SharedLatency         = 3;  // L1 with three rotators: l's products, h's products, h's narrowing
  localparam int unsigned L2Latency               = 3;  // L2: weights, weighted sums, narrowing
  localparam int unsigned RenormTableLatency      = 4;  // |v|^2, table read, v y, narrowing
  localparam int unsigned RenormNewtonLatency     = 7;  // and Newton's y^2, m y^2, correction
  localparam int unsigned A1FixedStages           = 3;  // A1 = 2 n + 3: alignment, K multiply, rounding
  localparam int unsigned A3Latency               = 5;  // A3: cosines, combine, narrow, power, code

  // Stage timing of the pipe (microarchitecture.*, TIMING.md). A stage's
  // latency may exceed its unit's (a delay line pads it), never fall short.
  localparam int unsigned DefaultPipes            = 1;  // microarchitecture.pipes
  localparam int unsigned DefaultL1Latency        = 4;  // microarchitecture.l1_latency
  localparam int unsigned DefaultL1Ii             = 2;  // microarchitecture.l1_ii
  localparam int unsigned DefaultL1Depth          = 32;  // microarchitecture.l1_fifo_depth
  localparam int unsigned DefaultL2StageLatency   = 3;  // microarchitecture.l2_latency
  localparam int unsigned DefaultL2Ii             = 1;  // microarchitecture.l2_ii
  localparam int unsigned DefaultL2Depth          = 4;  // microarchitecture.l2_fifo_depth
  localparam int unsigned DefaultA1StageLatency   = 27;  // microarchitecture.a1_latency
  localparam int unsigned DefaultA1Ii             = 1;  // microarchitecture.a1_ii
  localparam int unsigned DefaultA1Depth          = 28;  // microarchitecture.a1_fifo_depth
  localparam int unsigned DefaultA2Depth          = 24;  // microarchitecture.a2_fifo_depth
  localparam int unsigned DefaultA3StageLatency   = 5;  // microarchitecture.a3_latency
  localparam int unsigned DefaultA3Ii             = 1;  // microarchitecture.a3_ii
  localparam int unsigned DefaultA3Depth          = 6;  // microarchitecture.a3_fifo_depth
  localparam int unsigned DefaultStateBuffers     = 1;  // microarchitecture.state_buffers
  localparam int unsigned DefaultTableWriteRate   = 1;  // microarchitecture.table_write_rate

  // The configuration port's register map (model/include/bm/model/pipe_state.hpp,
  // rtl/REGISTERS.md). A3 reads the power table StateReadOffset cycles after
  // it accepts a fragment.
  localparam int unsigned CfgAddrBits             = 16;
  localparam int unsigned CfgDataBits             = 64;
  localparam int unsigned RegAmbient              = 0;  // AMBIENT
  localparam int unsigned RegSpecular             = 1;  // SPECULAR
  localparam int unsigned RegCommit               = 2;  // COMMIT
  localparam int unsigned SpecTableBase           = 4096;  // SPEC_TABLE[0]
  localparam int unsigned StateReadOffset         = 2;

endpackage
