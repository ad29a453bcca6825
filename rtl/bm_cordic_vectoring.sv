// A pipelined vectoring CORDIC (DATAPATH.md section 3, `cordic_vectoring`):
// one micro-rotation per register stage, so Iterations cycles of latency and
// one vector accepted per cycle.
//
// Iteration i, on (x, y) with x >= 0 and the angle accumulator acc:
//   y >= 0: x <- x + (y >>> i), y <- y - (x >>> i), acc <- acc + atan[i]
//   y <  0: x <- x - (y >>> i), y <- y + (x >>> i), acc <- acc - atan[i]
// with both updates taken from the values before the iteration. acc starts at
// angle_i, so a caller's pre-rotation rides in the same adder chain. The
// accumulator wraps modulo 2^AngleWidth; the caller sizes it so that the
// wrap is either impossible or harmless (a binary angle wraps at +-pi anyway).
//
// atan[i] comes from the shared table generator's $readmemh file (entries of
// AtanBits bits, DATAPATH.md section 4); every stage reads a constant address,
// so synthesis folds the ROM into constants.
//
// Handshake (valid/ready, as everywhere in bumpsim): a transfer happens on a
// clock edge with valid and ready both high; a raised valid, and the data with
// it, stay unchanged until that transfer. The pipeline advances as a whole
// whenever its output register is empty or being taken:
//   ready_o = ready_i | ~valid_o.
// So valid_o is a register output and never depends on ready_i, and without
// back-pressure every vector leaves exactly Iterations cycles after entering.
// user_i is carried along unchanged (order tags, side-band data).
module bm_cordic_vectoring #(
  parameter int unsigned Width      = bm_pkg::DefaultCordicFracBits + 5,  // x, y
  parameter int unsigned Iterations = bm_pkg::DefaultCordicIterations,
  parameter int unsigned AtanBits   = bm_pkg::DefaultAngleBits + bm_pkg::DefaultCordicGuardBits,
  parameter int unsigned AngleWidth = AtanBits,  // the accumulator, >= AtanBits
  parameter int unsigned UserWidth  = 1,
  parameter              AtanFile   = "bm_atan.memh"
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,
  input  logic                         valid_i,
  output logic                         ready_o,
  input  logic signed [Width-1:0]      x_i,  // must be >= 0
  input  logic signed [Width-1:0]      y_i,
  input  logic signed [AngleWidth-1:0] angle_i,
  input  logic        [UserWidth-1:0]  user_i,
  output logic                         valid_o,
  input  logic                         ready_i,
  output logic signed [Width-1:0]      magnitude_o,  // final x: K |(x, y)|
  output logic signed [AngleWidth-1:0] angle_o,      // angle_i + sum of +-atan[i]
  output logic        [UserWidth-1:0]  user_o
);

  logic [AtanBits-1:0] atan_rom [0:Iterations-1];
  initial begin
    $readmemh(AtanFile, atan_rom);
  end

  logic advance;
  assign advance = ready_i | ~valid_o;
  assign ready_o = advance;

  // Stage i holds the state after iteration i. Packed 2-D arrays would be the
  // natural container, but Yosys 0.23 mis-sizes them; signals local to each
  // generate block, linked by name, work in both Yosys and Verilator.
  for (genvar i = 0; i < Iterations; i++) begin : g_iter
    logic                         valid_in;
    logic signed [Width-1:0]      x_in, y_in;
    logic signed [AngleWidth-1:0] angle_in;
    logic        [UserWidth-1:0]  user_in;
    if (i == 0) begin : g_from_ports
      assign valid_in = valid_i;
      assign x_in     = x_i;
      assign y_in     = y_i;
      assign angle_in = angle_i;
      assign user_in  = user_i;
    end else begin : g_from_stage
      assign valid_in = g_iter[i-1].valid_q;
      assign x_in     = g_iter[i-1].x_q;
      assign y_in     = g_iter[i-1].y_q;
      assign angle_in = g_iter[i-1].angle_q;
      assign user_in  = g_iter[i-1].user_q;
    end

    logic signed [Width-1:0]      x_shifted, y_shifted;
    logic signed [AngleWidth-1:0] atan_step;
    assign x_shifted = x_in >>> i;
    assign y_shifted = y_in >>> i;
    assign atan_step = AngleWidth'(atan_rom[i]);

    logic                         valid_d, valid_q;
    logic signed [Width-1:0]      x_d, x_q, y_d, y_q;
    logic signed [AngleWidth-1:0] angle_d, angle_q;
    logic        [UserWidth-1:0]  user_d, user_q;

    always_comb begin
      valid_d = valid_q;
      x_d     = x_q;
      y_d     = y_q;
      angle_d = angle_q;
      user_d  = user_q;
      if (advance) begin
        valid_d = valid_in;
        user_d  = user_in;
        if (y_in[Width-1]) begin
          x_d     = x_in - y_shifted;
          y_d     = y_in + x_shifted;
          angle_d = angle_in - atan_step;
        end else begin
          x_d     = x_in + y_shifted;
          y_d     = y_in - x_shifted;
          angle_d = angle_in + atan_step;
        end
      end
    end

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q <= 1'b0;
      end else begin
        valid_q <= valid_d;
      end
    end

    // Data registers need no reset: nothing reads them while valid_q is low.
    always_ff @(posedge clk_i) begin
      x_q     <= x_d;
      y_q     <= y_d;
      angle_q <= angle_d;
      user_q  <= user_d;
    end
  end

  assign valid_o     = g_iter[Iterations-1].valid_q;
  assign magnitude_o = g_iter[Iterations-1].x_q;
  assign angle_o     = g_iter[Iterations-1].angle_q;
  assign user_o      = g_iter[Iterations-1].user_q;

  // The residual y of the last iteration is not an output; synthesis drops it.
  logic unused_residual;
  assign unused_residual = ^g_iter[Iterations-1].y_q;

`ifndef SYNTHESIS
  // The handshake rule on both sides (an upstream that breaks it loses
  // vectors), and one vector per iteration stage at most.
  bm_stream_checker #(
    .InWidth ($bits({x_i, y_i, angle_i, user_i})),
    .OutWidth($bits({magnitude_o, angle_o, user_o})),
    .Limit   (Iterations),
    .Unit    ("bm_cordic_vectoring"),
    .Items   ("vectors")
  ) u_checker (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (valid_i),
    .in_ready_i (ready_o),
    .in_data_i  ({x_i, y_i, angle_i, user_i}),
    .out_valid_i(valid_o),
    .out_ready_i(ready_i),
    .out_data_i ({magnitude_o, angle_o, user_o})
  );
  // Vectoring needs x >= 0 (the caller's pre-rotation provides it).
  assert property (@(posedge clk_i) disable iff (!rst_ni) valid_i |-> !x_i[Width-1])
    else $error("bm_cordic_vectoring: negative x_i");
`endif

endmodule
