// A fixed delay of Latency cycles for a valid bit and its data: what goes in
// on cycle c comes out on cycle c + Latency. It never stalls. Latency 0 is a
// wire, so a stage can pad a unit to a longer configured latency with
// Latency = configured - intrinsic, including none.
//
// The valid bits are reset; the data registers are not (the valid bits say
// which hold items), as in bm_credit_stage and bm_fifo.
module bm_delay_line #(
  parameter int unsigned Width   = 8,
  parameter int unsigned Latency = 1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  input  logic [Width-1:0] data_i,
  output logic             valid_o,
  output logic [Width-1:0] data_o
);

  if (Latency == 0) begin : g_wire
    logic unused_clock;
    assign unused_clock = clk_i ^ rst_ni;
    assign valid_o = valid_i;
    assign data_o  = data_i;
  end else begin : g_registers
    // Register i (block g_stage[i]) holds the item that went in i + 1 cycles
    // ago; one register per block, as in bm_fifo, because Yosys 0.23 handles
    // packed 2-D arrays poorly.
    for (genvar i = 0; i < Latency; i++) begin : g_stage
      logic             valid_d, valid_q;
      logic [Width-1:0] data_d, data_q;
      if (i == 0) begin : g_from_input
        assign valid_d = valid_i;
        assign data_d  = data_i;
      end else begin : g_from_previous
        assign valid_d = g_stage[i-1].valid_q;
        assign data_d  = g_stage[i-1].data_q;
      end
      always_ff @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          valid_q <= 1'b0;
        end else begin
          valid_q <= valid_d;
        end
      end
      always_ff @(posedge clk_i) begin
        data_q <= data_d;
      end
    end
    assign valid_o = g_stage[Latency-1].valid_q;
    assign data_o  = g_stage[Latency-1].data_q;
  end

endmodule
