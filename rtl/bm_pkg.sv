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
  localparam int unsigned DefaultCoefFracBits = 10;     // host.coef_frac_bits (Q)
  // light_unit
  localparam int unsigned DefaultInterpBits = 18;       // light_unit.interp_bits: A1 input s2.16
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
  // A1 is one register stage for alignment and the half-turn pre-rotation, one
  // per phi CORDIC iteration, one for the K multiply and the quarter-turn
  // pre-rotation, one per theta CORDIC iteration, and one for the final
  // rounding: 2 n + 3.
  localparam int unsigned A1FixedStages = 3;
  // A3: cosine ROMs, product-to-sum combine, narrowing and power-table read,
  // interpolation and intensity, output code.
  localparam int unsigned A3Latency = 5;

endpackage
