// A signed value sign-extended or cut to OutWidth bits. Cutting is only used
// where the instantiating unit has shown that the dropped bits are copies of
// the sign (the range analysis in DATAPATH.md); they are collected in an
// unused_ signal so that lint sees the intent. Purely combinational.
module bm_resize #(
  parameter int unsigned InWidth  = 16,
  parameter int unsigned OutWidth = 16
) (
  input  logic signed [InWidth-1:0]  value_i,
  output logic signed [OutWidth-1:0] value_o
);

  if (OutWidth > InWidth) begin : g_extend
    assign value_o = {{(OutWidth - InWidth){value_i[InWidth-1]}}, value_i};
  end else if (OutWidth == InWidth) begin : g_same
    assign value_o = value_i;
  end else begin : g_cut
    assign value_o = value_i[OutWidth-1:0];
    logic unused_sign_copies;
    assign unused_sign_copies = ^value_i[InWidth-1:OutWidth];
  end

endmodule
