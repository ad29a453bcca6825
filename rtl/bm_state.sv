// The programmable state of one pipe and its configuration port: StateBuffers
// copies (1 or 2) of the material (ambient and specular weight, u1.Q) and of
// the power table, which the host writes at run time (rtl/REGISTERS.md lists
// the registers). This module holds the material registers, decodes the
// writes, keeps the sticky error bits and counts the fragments in flight per
// copy; the power tables themselves live in bm_a3_shade, behind the write
// port table_*_o.
//
// Copies. active_q (reset 0; constant 0 with one buffer) is the copy the
// fragments entering L2 take (frag_copy_o, carried to A3 with the fragment).
// Writes go to the target copy tgt = (StateBuffers == 1) ? 0 : ~active_q;
// RegCommit with two buffers flips active_q, so the fragments that follow
// take what was written. count_q[b] counts the fragments of copy b that have
// entered L2 (frag_issue_i) and not yet read the power table in A3
// (read_valid_i, read_copy_i: A3's issue delayed by bm_pkg::StateReadOffset
// cycles); an issue and a read in one cycle both count.
//
// Handshake. A write happens on a cycle with cfg_valid_i and cfg_ready_o high;
// cfg_ready_o = (count_q[tgt] == 0), from registers only: nothing reads the
// target copy then, so a write never changes the state of a fragment in
// flight. With one buffer that is a drained pipe; with two, the copy that the
// fragments before the last commit use. Valid and data stay unchanged until
// the write (asserted).
//
// Decode (Q = CoefFracBits, Es = SpecEntryBits, N = 2^SpecAddrBits + 1,
// R = TableWriteRate); a write with an error sets its bit in cfg_error_o
// (sticky until reset) and changes nothing:
//   RegAmbient, RegSpecular  the weight of copy tgt from cfg_data_i[Q:0];
//                            a bit set above it: error 2 (too wide)
//   RegCommit                two buffers: active_q <= ~active_q (data ignored)
//   SpecTableBase + k, k < N entries k .. k + E - 1 of copy tgt's table, E =
//                            min(R, N - k), entry j from cfg_data_i[j Es +: Es];
//                            a bit set at or above E Es: error 2
//   SpecTableBase + k, N <= k < 2^15   error 1 (table index out of range)
//   any other address        error 0 (unmapped)
//   any write while a triangle is in L1 or its set-up waits in L1's FIFO
//   (triangles accepted by L1 minus set-ups popped by L2, tri_accept_i and
//   setup_pop_i, not zero): error 3 (a state change inside a triangle)
//
// The material registers have no reset (the host writes them before the first
// draw); ambient_o and specular_o are those of copy material_copy_i (A3's
// accept selects the fragment's copy).
module bm_state #(
  parameter int unsigned CoefFracBits   = bm_pkg::DefaultCoefFracBits,
  parameter int unsigned SpecAddrBits   = bm_pkg::DefaultSpecAddrBits,
  parameter int unsigned SpecEntryBits  = bm_pkg::DefaultSpecEntryBits,
  parameter int unsigned StateBuffers   = bm_pkg::DefaultStateBuffers,   // 1 or 2
  parameter int unsigned TableWriteRate = bm_pkg::DefaultTableWriteRate, // entries per write, 1..8
  parameter int unsigned Triangles      = bm_pkg::DefaultL1Depth,  // most triangles L1 holds
  // most fragments between L2's accept and A3's table read (the stages' credits)
  parameter int unsigned Fragments      = bm_pkg::DefaultL2Depth + bm_pkg::DefaultA1Depth +
                                          bm_pkg::DefaultA2Depth + bm_pkg::DefaultA3Depth,
  // The port widths. Named here because a port range that names the package
  // makes Verilator 5.006 report every package constant the unit leaves unused.
  localparam int unsigned CfgAddrBits   = bm_pkg::CfgAddrBits,
  localparam int unsigned CfgDataBits   = bm_pkg::CfgDataBits
) (
  input  logic                                    clk_i,
  input  logic                                    rst_ni,
  // configuration port
  input  logic                                    cfg_valid_i,
  output logic                                    cfg_ready_o,
  input  logic [CfgAddrBits-1:0]                  cfg_addr_i,
  input  logic [CfgDataBits-1:0]                  cfg_data_i,
  output logic [3:0]                              cfg_error_o,  // sticky: {pending, wide, range, unmapped}
  // the pipe's events
  input  logic                                    tri_accept_i,  // L1 accepts a triangle
  input  logic                                    setup_pop_i,   // L2 pops a set-up
  input  logic                                    frag_issue_i,  // a fragment enters L2 ...
  output logic                                    frag_copy_o,   // ... and takes this copy
  input  logic                                    read_valid_i,  // a fragment reads the power table
  input  logic                                    read_copy_i,   // that fragment's copy
  // the material of one copy, for A3's accept
  input  logic                                    material_copy_i,
  output logic [CoefFracBits:0]                   ambient_o,
  output logic [CoefFracBits:0]                   specular_o,
  // power-table write port (bm_a3_shade)
  output logic                                    table_we_o,
  output logic                                    table_copy_o,
  output logic [SpecAddrBits:0]                   table_index_o,  // k
  output logic [TableWriteRate*SpecEntryBits-1:0] table_data_o,   // entry j at [j Es +: Es]
  output logic [$clog2(TableWriteRate+1)-1:0]     table_count_o   // E
);

  localparam int unsigned AddrBits  = CfgAddrBits;
  localparam int unsigned DataBits  = CfgDataBits;
  localparam int unsigned Q         = CoefFracBits;
  localparam int unsigned Es        = SpecEntryBits;
  localparam int unsigned R         = TableWriteRate;
  localparam int unsigned Entries   = (1 << SpecAddrBits) + 1;  // N
  localparam int unsigned TableBase = bm_pkg::SpecTableBase;
  localparam int unsigned WindowBits = 15;  // the table's address window: 2^15 entries
  localparam int unsigned CountBits = $clog2(Fragments + 1);
  localparam int unsigned TriBits   = $clog2(Triangles + 1);
  localparam int unsigned RateBits  = $clog2(R + 1);

  // Error bits of cfg_error_o.
  localparam int unsigned ErrUnmapped = 0;
  localparam int unsigned ErrRange    = 1;
  localparam int unsigned ErrWide     = 2;
  localparam int unsigned ErrPending  = 3;

  localparam logic [AddrBits-1:0] AddrAmbient  = AddrBits'(bm_pkg::RegAmbient);
  localparam logic [AddrBits-1:0] AddrSpecular = AddrBits'(bm_pkg::RegSpecular);
  localparam logic [AddrBits-1:0] AddrCommit   = AddrBits'(bm_pkg::RegCommit);
  localparam logic [AddrBits-1:0] AddrTable    = AddrBits'(TableBase);
  localparam logic [AddrBits:0]   TableEntries = (AddrBits + 1)'(Entries);
  localparam logic [AddrBits-1:0] WindowSize   = AddrBits'(1 << WindowBits);
  localparam logic [AddrBits-1:0] RateCount    = AddrBits'(R);
  // The bits a weight may use.
  localparam logic [DataBits-1:0] MaterialBits = {{(DataBits - Q - 1){1'b0}}, {(Q + 1){1'b1}}};

  // ---------------------------------------------------------------- copies
  logic active, target;  // active_q; the write target tgt
  logic [StateBuffers*CountBits-1:0] counts;  // count_q[b] at field b
  logic [CountBits-1:0]              target_count;
  logic                              commit;  // an accepted RegCommit

  if (StateBuffers == 2) begin : g_double
    logic active_d, active_q;
    always_comb begin
      active_d = active_q;
      if (commit) begin
        active_d = ~active_q;
      end
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        active_q <= 1'b0;
      end else begin
        active_q <= active_d;
      end
    end
    assign active       = active_q;
    assign target       = ~active_q;
    assign target_count = active_q ? counts[0 +: CountBits] : counts[CountBits +: CountBits];
  end else begin : g_single
    logic unused_commit;
    assign unused_commit = commit;
    assign active        = 1'b0;
    assign target        = 1'b0;
    assign target_count  = counts[0 +: CountBits];
  end

  assign frag_copy_o = active;
  assign cfg_ready_o = target_count == '0;

  // Block g_count[b]: the fragments of copy b between L2's accept and the table read.
  for (genvar b = 0; b < StateBuffers; b++) begin : g_count
    logic                 issued, read;
    logic [CountBits-1:0] count_d, count_q;
    assign issued = frag_issue_i & (active == 1'(b));
    assign read   = read_valid_i & (StateBuffers == 1 || read_copy_i == 1'(b));
    always_comb begin
      count_d = count_q;
      if (issued && !read) begin
        count_d = count_q + 1'b1;
      end else if (!issued && read) begin
        count_d = count_q - 1'b1;
      end
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        count_q <= '0;
      end else begin
        count_q <= count_d;
      end
    end
    assign counts[b*CountBits +: CountBits] = count_q;
`ifndef SYNTHESIS
    assert property (@(posedge clk_i) disable iff (!rst_ni) read |-> count_q != '0)
      else $error("bm_state: copy %0d: a table read with no fragment in flight", b);
    assert property (@(posedge clk_i) disable iff (!rst_ni)
        issued && !read |-> count_q != {CountBits{1'b1}})
      else $error("bm_state: copy %0d: more fragments in flight than Fragments (%0d)", b,
                  Fragments);
`endif
  end

  // ---------------------------------------------------------------- pending triangles
  logic [TriBits-1:0] triangles_d, triangles_q;
  always_comb begin
    triangles_d = triangles_q;
    if (tri_accept_i && !setup_pop_i) begin
      triangles_d = triangles_q + 1'b1;
    end else if (!tri_accept_i && setup_pop_i) begin
      triangles_d = triangles_q - 1'b1;
    end
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      triangles_q <= '0;
    end else begin
      triangles_q <= triangles_d;
    end
  end

  // ---------------------------------------------------------------- decode
  // The table window: offset k = addr - SpecTableBase, E entries from k.
  logic [AddrBits-1:0] offset, remaining;
  logic                in_window, in_table;
  logic [R-1:0]        lane_valid;  // entry k + j exists
  logic [DataBits-1:0] table_bits;  // the bits of the beat's E entries
  assign offset    = cfg_addr_i - AddrTable;
  assign in_window = (cfg_addr_i >= AddrTable) && (offset < WindowSize);
  assign in_table  = in_window && ({1'b0, offset} < TableEntries);
  assign remaining = TableEntries[AddrBits-1:0] - offset;  // N - k, >= 1 in the table

  for (genvar j = 0; j < R; j++) begin : g_lane
    assign lane_valid[j] = remaining > AddrBits'(j);
    assign table_bits[j*Es +: Es] = {Es{lane_valid[j]}};
  end
  if (R * Es < DataBits) begin : g_beat_pad
    assign table_bits[DataBits-1:R*Es] = '0;
  end

  logic       write, accepted;
  logic [3:0] fault;  // the errors of this write
  logic       set_ambient, set_specular;
  always_comb begin
    fault = '0;
    if (cfg_addr_i == AddrAmbient || cfg_addr_i == AddrSpecular) begin
      fault[ErrWide] = |(cfg_data_i & ~MaterialBits);
    end else if (cfg_addr_i == AddrCommit) begin
      fault[ErrWide] = 1'b0;  // data ignored
    end else if (in_table) begin
      fault[ErrWide] = |(cfg_data_i & ~table_bits);
    end else if (in_window) begin
      fault[ErrRange] = 1'b1;
    end else begin
      fault[ErrUnmapped] = 1'b1;
    end
    fault[ErrPending] = triangles_q != '0;
  end

  assign write        = cfg_valid_i & cfg_ready_o;
  assign accepted     = write & (fault == '0);
  assign set_ambient  = accepted & (cfg_addr_i == AddrAmbient);
  assign set_specular = accepted & (cfg_addr_i == AddrSpecular);
  assign commit       = accepted & (cfg_addr_i == AddrCommit);

  assign table_we_o    = accepted & in_table;
  assign table_copy_o  = target;
  assign table_index_o = offset[SpecAddrBits:0];
  assign table_data_o  = cfg_data_i[R*Es-1:0];
  assign table_count_o = remaining >= RateCount ? RateBits'(R) : remaining[RateBits-1:0];

  logic [3:0] error_d, error_q;
  always_comb begin
    error_d = error_q;
    if (write) begin
      error_d = error_q | fault;
    end
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      error_q <= '0;
    end else begin
      error_q <= error_d;
    end
  end
  assign cfg_error_o = error_q;

  // ---------------------------------------------------------------- material
  // Block g_material[b]: copy b's weights; field b of the buses.
  logic [StateBuffers*(Q+1)-1:0] ambients, speculars;
  for (genvar b = 0; b < StateBuffers; b++) begin : g_material
    logic [Q:0] ambient_d, ambient_q, specular_d, specular_q;
    always_comb begin
      ambient_d  = ambient_q;
      specular_d = specular_q;
      if (set_ambient && target == 1'(b)) begin
        ambient_d = cfg_data_i[Q:0];
      end
      if (set_specular && target == 1'(b)) begin
        specular_d = cfg_data_i[Q:0];
      end
    end
    always_ff @(posedge clk_i) begin
      ambient_q  <= ambient_d;
      specular_q <= specular_d;
    end
    assign ambients[b*(Q+1) +: Q+1]  = ambient_q;
    assign speculars[b*(Q+1) +: Q+1] = specular_q;
  end

  if (StateBuffers == 2) begin : g_material_select
    assign ambient_o  = material_copy_i ? ambients[Q+1 +: Q+1] : ambients[0 +: Q+1];
    assign specular_o = material_copy_i ? speculars[Q+1 +: Q+1] : speculars[0 +: Q+1];
  end else begin : g_material_single
    logic unused_copies;
    assign unused_copies = material_copy_i ^ read_copy_i;
    assign ambient_o     = ambients;
    assign specular_o    = speculars;
  end

`ifndef SYNTHESIS
  initial begin
    if (StateBuffers != 1 && StateBuffers != 2) begin
      $fatal(1, "bm_state: StateBuffers is %0d, not 1 or 2", StateBuffers);
    end
    if (R < 1 || R > 8 || R * Es > DataBits) begin
      $fatal(1, "bm_state: TableWriteRate %0d: 1 to 8 entries of %0d bits in %0d data bits", R,
             Es, DataBits);
    end
    if (Q + 1 >= DataBits || SpecAddrBits >= WindowBits ||
        TableBase + (1 << WindowBits) > (1 << AddrBits)) begin
      $fatal(1, "bm_state: the register map does not fit the configuration port");
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      cfg_valid_i && !cfg_ready_o |=> cfg_valid_i && $stable({cfg_addr_i, cfg_data_i}))
    else $error("bm_state: a configuration write changed while stalled");
  assert property (@(posedge clk_i) disable iff (!rst_ni) setup_pop_i |-> triangles_q != '0)
    else $error("bm_state: a set-up popped with no triangle in L1");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      tri_accept_i && !setup_pop_i |-> triangles_q != {TriBits{1'b1}})
    else $error("bm_state: more triangles in L1 than Triangles (%0d)", Triangles);
`endif

endmodule
