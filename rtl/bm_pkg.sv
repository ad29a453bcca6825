// Shared constants of the bumpsim RTL.
//
// The Default* values mirror the defaults of the parameter set
// (model/include/bm/model/params.hpp); a unit's parameters default to them, and
// any other parameter set is passed with -G (the RTL tests derive those values
// from the same JSON file the C++ datapath reads).
package bm_pkg;

  // Rounding modes of DATAPATH.md section 0. They are plain integers, not an
  // enum, because Yosys 0.23 rejects enum-typed parameters.
  localparam int unsigned RoundTruncate   = 0;  // floor, SC_TRN
  localparam int unsigned RoundHalfUp     = 1;  // nearest, ties towards +inf, SC_RND
  localparam int unsigned RoundConvergent = 2;  // nearest, ties to even, SC_RND_CONV

  // host
  localparam int unsigned DefaultFrameBits    = 16;     // host.frame_bits (F)
  localparam int unsigned DefaultVectorBits   = 16;     // host.vector_bits (Vb)
  localparam int unsigned DefaultBaryFracBits = 16;     // host.bary_frac_bits (W)
  localparam int unsigned DefaultCoefFracBits = 10;     // host.coef_frac_bits (Q)
  // light_unit
  localparam int unsigned DefaultVertexBits      = 16;  // light_unit.vertex_bits (V)
  localparam int unsigned DefaultVertexRounding  = RoundConvergent;  // light_unit.vertex_rounding
  localparam int unsigned DefaultInterpBits      = 18;  // light_unit.interp_bits: A1 input s2.16
  localparam int unsigned DefaultInterpRounding  = RoundConvergent;  // light_unit.interp_rounding
  localparam int unsigned DefaultRenormAddrBits  = 8;   // light_unit.renorm_addr_bits (a)
  localparam int unsigned DefaultRenormEntryBits = 16;  // light_unit.renorm_entry_bits: u2.14
  localparam int unsigned DefaultRenormRounding  = RoundConvergent;  // light_unit.renorm_rounding
  // angular_unit
  localparam int unsigned DefaultAngleBits       = 12;  // A
  localparam int unsigned DefaultCordicIterations = 12; // n
  localparam int unsigned DefaultCordicFracBits  = 16;  // C
  localparam int unsigned DefaultCordicGuardBits = 4;   // G
  localparam int unsigned DefaultCordicRounding  = RoundHalfUp;
  localparam int unsigned DefaultCosAddrBits     = 10;
  localparam int unsigned DefaultCosEntryBits    = 12;  // E
  localparam int unsigned DefaultShadeFracBits   = 12;  // S
  localparam int unsigned DefaultShadeRounding   = RoundHalfUp;
  localparam int unsigned DefaultSpecAddrBits    = 8;
  localparam int unsigned DefaultSpecEntryBits   = 12;  // Es
  localparam int unsigned DefaultOutputBits      = 8;   // B
  localparam int unsigned DefaultOutputRounding  = RoundHalfUp;

  // Fixed latencies (cycles from acceptance to valid output without stalls).
  // L1: the exact dot products, then their narrowing and saturation.
  localparam int unsigned L1Latency = 2;
  // L2: the weights, the exact weighted sums, then narrowing and saturation.
  localparam int unsigned L2Latency = 3;
  // Renormalization: |v|^2, table read, the exact products v y, narrowing;
  // Newton adds its three steps (y^2, m y^2, the correction).
  localparam int unsigned RenormTableLatency  = 4;
  localparam int unsigned RenormNewtonLatency = RenormTableLatency + 3;
  // A1 is one register stage for alignment and the half-turn pre-rotation, one
  // per phi CORDIC iteration, one for the K multiply and the quarter-turn
  // pre-rotation, one per theta CORDIC iteration, and one for the final
  // rounding: 2 n + 3.
  localparam int unsigned A1FixedStages = 3;
  // A3: cosine ROMs, product-to-sum combine, narrowing and power-table read,
  // interpolation and intensity, output code.
  localparam int unsigned A3Latency = 5;

  // Renormalization in L2 (light_unit.renormalize).
  localparam int unsigned RenormOff    = 0;
  localparam int unsigned RenormTable  = 1;
  localparam int unsigned RenormNewton = 2;

  // The pipe (bm_pipe, bm_top). The texel word: model::texel_bytes rounds
  // T + P bits up to 1, 2, 4 or 8 bytes.
  localparam int unsigned DefaultTexelThetaBits = 10;  // host.texel_theta_bits (T)
  localparam int unsigned DefaultTexelPhiBits   = 10;  // host.texel_phi_bits (P)
  localparam int unsigned DefaultTexelBytes     = 4;
  // Stage timing (microarchitecture.*, TIMING.md). A stage's latency may
  // exceed its unit's (a delay line pads it), never fall short of it.
  localparam int unsigned DefaultL1Latency      = 4;   // l1: II 2 stands for three shared rotators
  localparam int unsigned DefaultL1Ii           = 2;
  localparam int unsigned DefaultL1Depth        = 32;
  localparam int unsigned DefaultL2StageLatency = 3;
  localparam int unsigned DefaultL2Ii           = 1;
  localparam int unsigned DefaultL2Depth        = 4;
  localparam int unsigned DefaultA1StageLatency = 27;  // 2 n + 3 at n = 12
  localparam int unsigned DefaultA1Ii           = 1;
  localparam int unsigned DefaultA1Depth        = 28;
  localparam int unsigned DefaultA2Depth        = 24;
  localparam int unsigned DefaultA3StageLatency = 5;
  localparam int unsigned DefaultA3Ii           = 1;
  localparam int unsigned DefaultA3Depth        = 6;

endpackage
