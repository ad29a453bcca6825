// Formal harness of bm_state, the configuration port (scripts/formal;
// TIMING.md section 10). Free inputs: the configuration writes (any address
// and data, held while stalled) and the pipe's events, constrained to what the
// pipe does: set-ups popped only for triangles in L1 (at most Triangles),
// fragments issued into L2 with the active copy and reading the power table
// in order (at most Fragments in between, each read naming the copy its
// fragment took). Ghosts: the triangles in L1 and the queue of the copies of
// the fragments in flight. Properties: the per-copy counts are the queue's,
// the port is ready exactly when no fragment of the target copy is in flight
// (from registers only: scripts/formal checks that structurally), no state a
// fragment in flight uses ever changes, no state changes inside a triangle,
// COMMIT alone switches the copy, errors are sticky and set by faulty writes
// only, and a table write goes to the entries its address names.
//
// probe_* are driven by the proof script (Yosys `connect` after `flatten`):
// field b of probe_counts from g_count[b].count_q, of probe_ambient and
// probe_specular from g_material[b], probe_triangles from triangles_q.
module bm_state_formal #(
  parameter int unsigned CoefFracBits   = 3,
  parameter int unsigned SpecAddrBits   = 2,
  parameter int unsigned SpecEntryBits  = 4,
  parameter int unsigned StateBuffers   = 2,
  parameter int unsigned TableWriteRate = 2,
  parameter int unsigned Triangles      = 2,
  parameter int unsigned Fragments      = 3
) (
  input logic                         clk_i,
  input logic                         rst_ni,
  input logic                         cfg_valid_i,
  input logic [bm_pkg::CfgAddrBits-1:0] cfg_addr_i,
  input logic [bm_pkg::CfgDataBits-1:0] cfg_data_i,
  input logic                         tri_accept_i,
  input logic                         setup_pop_i,
  input logic                         frag_issue_i,
  input logic                         read_valid_i,
  input logic                         read_copy_i,
  input logic                         material_copy_i
);

  localparam int unsigned AddrBits  = bm_pkg::CfgAddrBits;
  localparam int unsigned DataBits  = bm_pkg::CfgDataBits;
  localparam int unsigned Q         = CoefFracBits;
  localparam int unsigned Es        = SpecEntryBits;
  localparam int unsigned R         = TableWriteRate;
  localparam int unsigned Entries   = (1 << SpecAddrBits) + 1;
  localparam int unsigned CountBits = $clog2(Fragments + 1);
  localparam int unsigned TriBits   = $clog2(Triangles + 1);
  localparam int unsigned RateBits  = $clog2(R + 1);
  localparam int unsigned GhostWidth = CountBits + 2;

  logic                                    cfg_ready_o, frag_copy_o;
  logic [3:0]                              cfg_error_o;
  logic [CoefFracBits:0]                   ambient_o, specular_o;
  logic                                    table_we_o, table_copy_o;
  logic [SpecAddrBits:0]                   table_index_o;
  logic [TableWriteRate*SpecEntryBits-1:0] table_data_o;
  logic [RateBits-1:0]                     table_count_o;

  logic [StateBuffers*CountBits-1:0] probe_counts;
  logic [StateBuffers*(Q+1)-1:0]     probe_ambient, probe_specular;
  logic [TriBits-1:0]                probe_triangles;

  bm_state #(
    .CoefFracBits  (CoefFracBits),
    .SpecAddrBits  (SpecAddrBits),
    .SpecEntryBits (SpecEntryBits),
    .StateBuffers  (StateBuffers),
    .TableWriteRate(TableWriteRate),
    .Triangles     (Triangles),
    .Fragments     (Fragments)
  ) u_dut (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .cfg_valid_i    (cfg_valid_i),
    .cfg_ready_o    (cfg_ready_o),
    .cfg_addr_i     (cfg_addr_i),
    .cfg_data_i     (cfg_data_i),
    .cfg_error_o    (cfg_error_o),
    .tri_accept_i   (tri_accept_i),
    .setup_pop_i    (setup_pop_i),
    .frag_issue_i   (frag_issue_i),
    .frag_copy_o    (frag_copy_o),
    .read_valid_i   (read_valid_i),
    .read_copy_i    (read_copy_i),
    .material_copy_i(material_copy_i),
    .ambient_o      (ambient_o),
    .specular_o     (specular_o),
    .table_we_o     (table_we_o),
    .table_copy_o   (table_copy_o),
    .table_index_o  (table_index_o),
    .table_data_o   (table_data_o),
    .table_count_o  (table_count_o)
  );

  // ---------------------------------------------------------------- ghosts
  logic [TriBits+1:0]    tri_d, tri_q;          // triangles in L1 or its FIFO
  logic [GhostWidth-1:0] frags_d, frags_q;      // fragments between issue and read
  logic [Fragments-1:0]  copies_d, copies_q;    // their copies, oldest at bit 0
  logic [GhostWidth-1:0] count0, count1;        // fragments in flight per copy
  always_comb begin
    count0 = '0;
    count1 = '0;
    for (int i = 0; i < Fragments; i++) begin
      if (GhostWidth'(i) < frags_q) begin
        if (copies_q[i]) count1 = count1 + 1'b1;
        else count0 = count0 + 1'b1;
      end
    end
  end

  logic                  target;  // the copy writes go to
  logic [GhostWidth-1:0] target_count;
  assign target       = StateBuffers == 1 ? 1'b0 : ~frag_copy_o;
  assign target_count = target ? count1 : count0;

  logic write, write_commit;
  assign write        = cfg_valid_i & cfg_ready_o;
  assign write_commit = write && cfg_addr_i == AddrBits'(bm_pkg::RegCommit) && tri_q == '0;

  always_comb begin
    tri_d    = tri_q + (TriBits + 2)'(tri_accept_i) - (TriBits + 2)'(setup_pop_i);
    frags_d  = frags_q;
    copies_d = copies_q;
    if (read_valid_i) begin
      frags_d  = frags_d - 1'b1;
      copies_d = copies_q >> 1;
    end
    if (frag_issue_i) begin
      for (int i = 0; i < Fragments; i++) begin
        if (GhostWidth'(i) == frags_d) copies_d[i] = frag_copy_o;
      end
      frags_d = frags_d + 1'b1;
    end
  end

  // last cycle's values
  logic                          running_q, stalled_q;
  logic [AddrBits-1:0]           addr_q;
  logic [DataBits-1:0]           data_q;
  logic                          copy_q, commit_q, write_q;
  logic [TriBits+1:0]            tri_last_q;
  logic [GhostWidth-1:0]         count0_q, count1_q;
  logic [3:0]                    error_q;
  logic [StateBuffers*(Q+1)-1:0] ambient_q, specular_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      tri_q     <= '0;
      frags_q   <= '0;
      running_q <= 1'b0;
      stalled_q <= 1'b0;
      commit_q  <= 1'b0;
      write_q   <= 1'b0;
    end else begin
      tri_q     <= tri_d;
      frags_q   <= frags_d;
      running_q <= 1'b1;
      stalled_q <= cfg_valid_i & ~cfg_ready_o;
      commit_q  <= write_commit;
      write_q   <= write;
    end
  end
  always_ff @(posedge clk_i) begin
    copies_q   <= copies_d;
    addr_q     <= cfg_addr_i;
    data_q     <= cfg_data_i;
    copy_q     <= frag_copy_o;
    tri_last_q <= tri_q;
    count0_q   <= count0;
    count1_q   <= count1;
    error_q    <= cfg_error_o;
    ambient_q  <= probe_ambient;
    specular_q <= probe_specular;
  end

  // ---------------------------------------------------------------- protocol
  initial assume (!rst_ni);
  always_comb begin
    if (rst_ni) begin
      if (stalled_q) assume (cfg_valid_i && cfg_addr_i == addr_q && cfg_data_i == data_q);
      assume (!setup_pop_i || tri_q != '0);
      assume (!tri_accept_i || setup_pop_i || tri_q < (TriBits + 2)'(Triangles));
      assume (!read_valid_i || frags_q != '0);
      assume (!(read_valid_i && StateBuffers == 2) || read_copy_i == copies_q[0]);
      assume (!frag_issue_i || read_valid_i || frags_q < GhostWidth'(Fragments));
    end
  end

  // ---------------------------------------------------------------- properties
  logic [AddrBits-1:0] offset;
  logic [AddrBits:0]   remaining;
  assign offset    = cfg_addr_i - AddrBits'(bm_pkg::SpecTableBase);
  assign remaining = (AddrBits + 1)'(Entries) - (AddrBits + 1)'(offset);

  always_comb begin
    if (rst_ni) begin
      a_triangles:  assert ((TriBits + 2)'(probe_triangles) == tri_q);
      a_bounds:     assert (frags_q <= GhostWidth'(Fragments) &&
                            tri_q <= (TriBits + 2)'(Triangles));
      a_count0:     assert (GhostWidth'(probe_counts[0 +: CountBits]) == count0);
      // ready exactly when no fragment of the target copy is in flight
      a_ready:      assert (cfg_ready_o == (target_count == '0));
      // a table write: the target copy, no fragment of it in flight, no
      // triangle pending, the entries its address names, no data beyond them
      a_table_copy: assert (!table_we_o || (table_copy_o == target && target_count == '0 &&
                                            tri_q == '0 && write));
      a_table_addr: assert (!table_we_o || (cfg_addr_i >= AddrBits'(bm_pkg::SpecTableBase) &&
                                            offset < AddrBits'(Entries) &&
                                            table_index_o == offset[SpecAddrBits:0] &&
                                            32'(table_count_o) == (remaining >= (AddrBits + 1)'(R) ?
                                                                   R : 32'(remaining)) &&
                                            (cfg_data_i >> (32'(table_count_o) * Es)) == '0 &&
                                            table_data_o == cfg_data_i[R*Es-1:0]));
    end
    if (rst_ni && running_q) begin
      // sticky errors, set only by a write, the pending bit by a write
      // inside a triangle
      a_sticky:      assert ((cfg_error_o & error_q) == error_q);
      a_error_write: assert (cfg_error_o == error_q || write_q);
      a_pending:     assert (!(write_q && tri_last_q != '0) || cfg_error_o[3]);
    end
  end

  if (StateBuffers == 2) begin : g_double
    always_comb begin
      if (rst_ni) begin
        a_count1: assert (GhostWidth'(probe_counts[CountBits +: CountBits]) == count1);
        // the material output follows material_copy_i (A3's accept)
        a_material_sel: assert (ambient_o == (material_copy_i ? probe_ambient[Q+1 +: Q+1] :
                                                                probe_ambient[0 +: Q+1]) &&
                                specular_o == (material_copy_i ? probe_specular[Q+1 +: Q+1] :
                                                                 probe_specular[0 +: Q+1]));
      end
      // COMMIT, accepted without a pending triangle, is the only switch
      if (rst_ni && running_q) a_commit: assert (frag_copy_o == (copy_q ^ commit_q));
    end
  end else begin : g_single
    always_comb begin
      if (rst_ni) a_one_copy: assert (!frag_copy_o && count1 == '0 &&
                                      ambient_o == probe_ambient && specular_o == probe_specular);
    end
  end

  // The material of copy b changes only by an accepted write to it (the
  // target then), with no fragment of that copy in flight and no triangle
  // pending, to the written value.
  for (genvar b = 0; b < StateBuffers; b++) begin : g_material
    logic [Q:0]            ambient_now, ambient_last, specular_now, specular_last;
    logic [GhostWidth-1:0] count_last;
    assign ambient_now   = probe_ambient[b*(Q+1) +: Q+1];
    assign ambient_last  = ambient_q[b*(Q+1) +: Q+1];
    assign specular_now  = probe_specular[b*(Q+1) +: Q+1];
    assign specular_last = specular_q[b*(Q+1) +: Q+1];
    assign count_last    = b == 0 ? count0_q : count1_q;
    always_comb begin
      if (rst_ni && running_q) begin
        if (ambient_now != ambient_last || specular_now != specular_last) begin
          assert (count_last == '0 && tri_last_q == '0 && write_q &&
                                   (StateBuffers == 1 || copy_q != 1'(b)) &&
                                   (data_q >> (Q + 1)) == '0);
        end
        if (ambient_now != ambient_last) begin
          assert (addr_q == AddrBits'(bm_pkg::RegAmbient) && ambient_now == data_q[Q:0]);
        end
        if (specular_now != specular_last) begin
          assert (addr_q == AddrBits'(bm_pkg::RegSpecular) &&
                              specular_now == data_q[Q:0]);
        end
      end
    end
  end
  // Reachability (scripts/formal runs these as covers): the assumptions
  // leave the corners the properties are about reachable, so no proof above
  // holds only because the harness never gets there.
  always_comb begin
    if (rst_ni) begin
      c_table_busy: cover (table_we_o && (StateBuffers == 1 || (target ? count0 : count1) != '0));
      c_full:       cover (frags_q == GhostWidth'(Fragments) && cfg_valid_i && !cfg_ready_o);
      c_commit:     cover (commit_q && frags_q != '0);
      c_pending:    cover (write && tri_q != '0);
    end
  end

endmodule
