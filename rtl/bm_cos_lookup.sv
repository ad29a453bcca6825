// Cosine of a binary angle from a quarter-wave table (DATAPATH.md section 6,
// `cosine_lookup`), with one register: the ROM read is synchronous, as a ROM
// macro or block RAM wants it, so cos_o follows angle_i one enabled cycle later.
//
// u = angle mod 2^A, quadrant q = u >> (A - 2), k = the top CosAddrBits bits of
// the offset within the quadrant; odd quadrants read the table backwards
// (k <- N - 1 - k, which is ~k in CosAddrBits bits; exact because the table
// samples bucket midpoints), and quadrants 1 and 2 negate the entry.
//
// The table is CosFile (bm_cos.memh from the shared generator): N =
// 2^CosAddrBits entries, u0.E. Without a reset: the enclosing pipeline's valid
// bits say when cos_o means something.
module bm_cos_lookup #(
  parameter int unsigned AngleBits    = bm_pkg::DefaultAngleBits,
  parameter int unsigned CosAddrBits  = bm_pkg::DefaultCosAddrBits,
  parameter int unsigned CosEntryBits = bm_pkg::DefaultCosEntryBits,
  parameter              CosFile      = "bm_cos.memh"
) (
  input  logic                         clk_i,
  input  logic                         en_i,
  input  logic        [AngleBits-1:0]  angle_i,
  output logic signed [CosEntryBits:0] cos_o  // s1.E
);

  localparam int unsigned Entries = 1 << CosAddrBits;

  logic [CosEntryBits-1:0] cos_rom [0:Entries-1];
  initial begin
    $readmemh(CosFile, cos_rom);
  end

  logic [1:0]             quadrant;
  logic [CosAddrBits-1:0] bucket, index;
  assign quadrant = angle_i[AngleBits-1:AngleBits-2];
  assign bucket   = angle_i[AngleBits-3 -: CosAddrBits];
  assign index    = quadrant[0] ? ~bucket : bucket;

  if (CosAddrBits < AngleBits - 2) begin : g_below_bucket
    // The offset bits below the table's resolution select nothing.
    logic unused_fine_offset;
    assign unused_fine_offset = ^angle_i[AngleBits-3-CosAddrBits:0];
  end

  logic [CosEntryBits-1:0] entry_d, entry_q;
  logic                    negate_d, negate_q;

  always_comb begin
    entry_d  = entry_q;
    negate_d = negate_q;
    if (en_i) begin
      entry_d  = cos_rom[index];
      negate_d = quadrant[1] ^ quadrant[0];
    end
  end

  always_ff @(posedge clk_i) begin
    entry_q  <= entry_d;
    negate_q <= negate_d;
  end

  // An entry is at most 2^E - 1, so its negation fits s1.E.
  assign cos_o = negate_q ? -$signed({1'b0, entry_q}) : $signed({1'b0, entry_q});

endmodule
