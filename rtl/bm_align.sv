// align(x, FromFrac -> ToFrac, Mode) of DATAPATH.md section 0: an exact left
// shift when fraction bits are added, a rounded right shift (bm_round) when
// they are removed. The result is sign-extended, or cut, to OutWidth bits: the
// instantiating unit chooses OutWidth so that every value its range analysis
// allows fits, and the bit-exact regression against the C++ datapath checks it.
// Unsigned values are passed with a zero bit on top. Purely combinational.
module bm_align #(
  parameter int unsigned InWidth  = 16,
  parameter int unsigned FromFrac = 14,
  parameter int unsigned ToFrac   = 14,
  parameter int unsigned Mode     = bm_pkg::RoundHalfUp,
  parameter int unsigned OutWidth = 16
) (
  input  logic signed [InWidth-1:0]  value_i,
  output logic signed [OutWidth-1:0] value_o
);

  if (ToFrac > FromFrac) begin : g_left
    localparam int unsigned ExactWidth = InWidth + ToFrac - FromFrac;
    logic signed [ExactWidth-1:0] exact;
    assign exact = {value_i, {(ToFrac - FromFrac){1'b0}}};
    bm_resize #(
      .InWidth (ExactWidth),
      .OutWidth(OutWidth)
    ) u_resize (
      .value_i(exact),
      .value_o(value_o)
    );
  end else begin : g_right
    localparam int unsigned Shift = FromFrac - ToFrac;
    logic signed [InWidth-Shift:0] exact;
    bm_round #(
      .InWidth(InWidth),
      .Shift  (Shift),
      .Mode   (Mode)
    ) u_round (
      .value_i(value_i),
      .value_o(exact)
    );
    bm_resize #(
      .InWidth (InWidth - Shift + 1),
      .OutWidth(OutWidth)
    ) u_resize (
      .value_i(exact),
      .value_o(value_o)
    );
  end

endmodule
