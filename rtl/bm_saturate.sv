// sat(x, fmt) of DATAPATH.md section 0 for a signed format: value_i clamped to
// the range of OutWidth-bit two's complement, with a flag when it was clamped
// (the datapath never wraps silently). Purely combinational.
module bm_saturate #(
  parameter int unsigned InWidth  = 18,
  parameter int unsigned OutWidth = 16
) (
  input  logic signed [InWidth-1:0]  value_i,
  output logic signed [OutWidth-1:0] value_o,
  output logic                       saturated_o
);

  if (OutWidth >= InWidth) begin : g_fits
    assign value_o     = OutWidth'(value_i);
    assign saturated_o = 1'b0;
  end else begin : g_clamp
    // In range exactly when the dropped bits all equal the new sign bit.
    logic fits;
    assign fits = (value_i[InWidth-1:OutWidth-1] == '0) || (value_i[InWidth-1:OutWidth-1] == '1);
    always_comb begin
      value_o     = value_i[OutWidth-1:0];
      saturated_o = 1'b0;
      if (!fits) begin
        saturated_o = 1'b1;
        value_o     = {value_i[InWidth-1], {(OutWidth - 1){~value_i[InWidth-1]}}};
      end
    end
  end

endmodule
