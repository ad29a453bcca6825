// A2, texel fetch (TIMING.md section 4, DATAPATH.md `decode_texel`): one
// texture-memory request per fragment, the texel word back in order, decoded
// into A-bit binary angles for A3.
//
// Timing. The stage takes a fragment on cycle a when it has a credit (fewer
// than Depth fragments accepted and not yet popped, as in bm_credit_stage)
// and the memory takes the request in the same cycle:
//   a[k] = max(in[k], a[k-1] + 1, p[k-D] + 1)        (req_ready_i always high)
// The request (req_valid_o, req_addr_o) is valid on that cycle. The memory
// answers in order, one response per cycle, with resp_valid_i on cycle
// r[k] - 1: the response register takes it at the edge that ends that cycle,
// so the fragment is at the output from cycle r[k] (the memory's data arrive
// at r[k], TIMING.md), where it waits in the output FIFO until A3 takes it,
// p[k] = a[A3][k]. A memory of latency 1 answers in the cycle of the request:
// a synchronous RAM whose output register is this stage's response register.
//
// Structure. bm_credits counts the credits. The fragment's other fields
// (user_i: the light angles and the pixel) wait in a FIFO of Depth entries
// from the accept to the response; the response register and the head of
// that FIFO form the tail item of bm_stage_output, which lets it leave at
// once when its FIFO is empty and A3 is ready, and parks it otherwise (the
// tail rule of bm_credit_stage). Credits bound the
// fragments inside to Depth, so neither FIFO ever overflows and resp_ready_o
// is always high.
//
// The address is the byte address of TIMING.md section 4,
// (j * tex_width_i + i) * TexelBytes, TexelBytes a power of two. The texel
// word holds theta in bits [T + P - 1 : P] and phi in [P - 1 : 0]; the decode
// is exact: theta << (A - 2 - T), phi << (A - P).
module bm_a2_fetch #(
  parameter int unsigned CoordBits      = 16,  // texel column and row
  parameter int unsigned AddrBits       = 32,  // byte address
  parameter int unsigned TexelBytes     = 4,   // model::texel_bytes: 1, 2, 4 or 8
  parameter int unsigned TexelThetaBits = 10,  // host.texel_theta_bits (T)
  parameter int unsigned TexelPhiBits   = 10,  // host.texel_phi_bits (P)
  parameter int unsigned AngleBits      = bm_pkg::DefaultAngleBits,  // A
  parameter int unsigned Depth          = 24,  // microarchitecture.a2_fifo_depth
  parameter int unsigned UserWidth      = 1
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  // fragments from A1
  input  logic                        valid_i,
  output logic                        ready_o,
  input  logic        [CoordBits-1:0] texel_i_i,
  input  logic        [CoordBits-1:0] texel_j_i,
  input  logic        [UserWidth-1:0] user_i,
  // the texture's row length, constant over a frame
  input  logic        [CoordBits-1:0] tex_width_i,
  // texture memory requests
  output logic                        req_valid_o,
  input  logic                        req_ready_i,
  output logic        [AddrBits-1:0]  req_addr_o,
  // texture memory responses, in request order
  input  logic                        resp_valid_i,
  output logic                        resp_ready_o,
  input  logic [8*TexelBytes-1:0]     resp_data_i,
  // fragments to A3
  output logic                        valid_o,
  input  logic                        ready_i,
  output logic        [AngleBits-1:0] normal_theta_o,
  output logic        [AngleBits-1:0] normal_phi_o,
  output logic        [UserWidth-1:0] user_o
);

  localparam int unsigned CountWidth  = $clog2(Depth + 1);
  localparam int unsigned WordBits    = 8 * TexelBytes;
  localparam int unsigned ByteShift   = $clog2(TexelBytes);
  localparam int unsigned OutWidth    = 2 * AngleBits + UserWidth;

  logic accept, pop, credit_free;
  logic [CountWidth-1:0] in_flight;

  // ---------------------------------------------------------------- credits
  assign req_valid_o = valid_i & credit_free;
  assign ready_o     = credit_free & req_ready_i;
  assign accept      = req_valid_o & req_ready_i;

  bm_credits #(
    .Depth(Depth)
  ) u_credits (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .accept_i(accept),
    .pop_i   (pop),
    .free_o  (credit_free),
    .count_o (in_flight)
  );

  // ---------------------------------------------------------------- request
  logic [2*CoordBits-1:0] row_start;
  logic [AddrBits-1:0]    texel_index;
  assign row_start   = texel_j_i * tex_width_i;
  assign texel_index = AddrBits'(row_start) + AddrBits'(texel_i_i);
  assign req_addr_o  = texel_index << ByteShift;

  // ---------------------------------------------------------------- waiting
  logic                 waiting_valid;
  logic [UserWidth-1:0] waiting_user;
  logic                 response_valid_q;
  // Credits keep the waiting FIFO from filling, so its ready is not needed.
  logic                 unused_waiting_ready;
  logic [CountWidth-1:0] unused_waiting_count;

  bm_fifo #(
    .Width(UserWidth),
    .Depth(Depth)
  ) u_waiting (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .valid_i(accept),
    .ready_o(unused_waiting_ready),
    .data_i (user_i),
    .valid_o(waiting_valid),
    .ready_i(response_valid_q),
    .data_o (waiting_user),
    .count_o(unused_waiting_count)
  );

  // ---------------------------------------------------------------- response
  logic                response_valid_d;
  logic [WordBits-1:0] response_word_d, response_word_q;
  assign resp_ready_o = 1'b1;

  always_comb begin
    response_valid_d = resp_valid_i;
    response_word_d  = response_word_q;
    if (resp_valid_i) response_word_d = resp_data_i;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      response_valid_q <= 1'b0;
    end else begin
      response_valid_q <= response_valid_d;
    end
  end

  always_ff @(posedge clk_i) begin
    response_word_q <= response_word_d;
  end

  // ---------------------------------------------------------------- decode
  logic [TexelThetaBits-1:0] theta_code;
  logic [TexelPhiBits-1:0]   phi_code;
  logic [AngleBits-1:0]      theta_angle, phi_angle;
  assign theta_code  = response_word_q[TexelPhiBits +: TexelThetaBits];
  assign phi_code    = response_word_q[0 +: TexelPhiBits];
  assign theta_angle = AngleBits'(theta_code) << (AngleBits - 2 - TexelThetaBits);
  assign phi_angle   = AngleBits'(phi_code) << (AngleBits - TexelPhiBits);

  logic [OutWidth-1:0] tail_data;
  assign tail_data = {theta_angle, phi_angle, waiting_user};

  // ---------------------------------------------------------------- output
  logic [OutWidth-1:0]   out_data;
  logic [CountWidth-1:0] out_fifo_count;

  bm_stage_output #(
    .Width(OutWidth),
    .Depth(Depth)
  ) u_output (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .tail_valid_i(response_valid_q),
    .tail_data_i (tail_data),
    .valid_o     (valid_o),
    .ready_i     (ready_i),
    .data_o      (out_data),
    .count_o     (out_fifo_count)
  );

  assign pop = valid_o & ready_i;
  assign {normal_theta_o, normal_phi_o, user_o} = out_data;

`ifndef SYNTHESIS
  // Outstanding requests: accepted, response not yet registered.
  logic [CountWidth-1:0] outstanding_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      outstanding_q <= '0;
    end else begin
      outstanding_q <= outstanding_q + CountWidth'(accept) - CountWidth'(resp_valid_i);
    end
  end
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      resp_valid_i |-> outstanding_q != '0 || accept)
    else $error("bm_a2_fetch: a memory response with no request outstanding");
  assert property (@(posedge clk_i) disable iff (!rst_ni) response_valid_q |-> waiting_valid)
    else $error("bm_a2_fetch: a response with no fragment waiting for it");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      32'(in_flight) == 32'(outstanding_q) + 32'(response_valid_q) + 32'(out_fifo_count))
    else $error("bm_a2_fetch: credits do not match the fragments inside");
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      req_valid_o && !req_ready_i |=> req_valid_o && $stable(req_addr_o))
    else $error("bm_a2_fetch: request changed while the memory stalled it");
`endif

endmodule
