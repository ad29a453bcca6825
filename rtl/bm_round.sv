// round(x, Shift, Mode) of DATAPATH.md section 0: the signed integer value_i
// divided by 2^Shift, rounded per Mode. The result is one bit wider than the
// quotient, because rounding the largest quotient up carries into a new bit.
// Purely combinational.
module bm_round #(
  parameter int unsigned InWidth = 16,
  parameter int unsigned Shift   = 1,
  parameter int unsigned Mode    = bm_pkg::RoundHalfUp
) (
  input  logic signed [InWidth-1:0]     value_i,
  output logic signed [InWidth-Shift:0] value_o
);

  if (Shift == 0) begin : g_exact
    // All three modes return x for a shift of zero.
    assign value_o = {value_i[InWidth-1], value_i};
  end else begin : g_shift
    logic [InWidth-Shift-1:0] quotient;  // floor(x / 2^Shift)
    logic                     round_up;
    assign quotient = value_i[InWidth-1:Shift];

    if (Mode == bm_pkg::RoundTruncate) begin : g_truncate
      assign round_up = 1'b0;
      logic unused_remainder;
      assign unused_remainder = ^value_i[Shift-1:0];
    end else begin : g_nearest
      // The discarded bits compared with one half: the top discarded bit says
      // "at least half", the ones below it say "more than half".
      logic half;
      logic above_half;
      assign half = value_i[Shift-1];
      if (Shift == 1) begin : g_no_sticky
        assign above_half = 1'b0;
      end else begin : g_sticky
        assign above_half = |value_i[Shift-2:0];
      end
      if (Mode == bm_pkg::RoundHalfUp) begin : g_half_up
        assign round_up = half;
        logic unused_above_half;
        assign unused_above_half = above_half;
      end else begin : g_convergent
        // A tie goes up only when that makes the quotient even.
        assign round_up = half & (above_half | quotient[0]);
      end
    end

    assign value_o = {quotient[InWidth-Shift-1], quotient} + {{(InWidth-Shift){1'b0}}, round_up};
  end

endmodule
