// An enabled shift register of Stages registers, Width bits each, for the
// side-band signals of a pipeline that advances as a whole (valid bits, tags,
// operands a later stage needs): en_i (the pipeline's advance) moves every
// stage at once, so what goes in on an enabled cycle comes out Stages enabled
// cycles later, beside the datapath registers of the same item. Stages = 0 is
// a wire.
//
// Reset = 1: every register resets to zero, asynchronously (a valid chain).
// Reset = 0: no reset, for data whose valid bits say when it means something;
// rst_ni is then unused.
module bm_pipe_reg #(
  parameter int unsigned Width  = 1,
  parameter int unsigned Stages = 1,
  parameter bit          Reset  = 1'b0
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             en_i,
  input  logic [Width-1:0] data_i,
  output logic [Width-1:0] data_o
);

  if (Stages == 0) begin : g_wire
    logic unused_control;
    assign unused_control = clk_i ^ rst_ni ^ en_i;
    assign data_o = data_i;
  end else begin : g_registers
    // Register i (block g_stage[i]) holds what went in i + 1 enabled cycles
    // ago; one register per block, as in bm_delay_line, because Yosys 0.23
    // handles packed 2-D arrays poorly.
    for (genvar i = 0; i < Stages; i++) begin : g_stage
      logic [Width-1:0] data_in, data_d, data_q;
      if (i == 0) begin : g_from_input
        assign data_in = data_i;
      end else begin : g_from_previous
        assign data_in = g_stage[i-1].data_q;
      end

      always_comb begin
        data_d = data_q;
        if (en_i) begin
          data_d = data_in;
        end
      end

      if (Reset) begin : g_reset
        always_ff @(posedge clk_i or negedge rst_ni) begin
          if (!rst_ni) begin
            data_q <= '0;
          end else begin
            data_q <= data_d;
          end
        end
      end else begin : g_no_reset
        always_ff @(posedge clk_i) begin
          data_q <= data_d;
        end
      end
    end
    assign data_o = g_stage[Stages-1].data_q;

    if (!Reset) begin : g_unused_reset
      logic unused_reset;
      assign unused_reset = rst_ni;
    end
  end

endmodule
