// Formal harness of bm_credits (scripts/formal). The user takes a credit
// only when free_o is high and pops only an item it holds (one accepted
// earlier, or in the same cycle, as in a zero-latency stage); a ghost count
// of the items accepted and not popped is the reference.
module bm_credits_formal #(
  parameter int unsigned Depth = 3
) (
  input logic clk_i,
  input logic rst_ni,
  input logic accept_i,
  input logic pop_i
);

  localparam int unsigned CountWidth = $clog2(Depth + 1);
  localparam int unsigned GhostWidth = CountWidth + 2;

  logic                  free_o;
  logic [CountWidth-1:0] count_o;

  bm_credits #(
    .Depth(Depth)
  ) u_dut (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .accept_i(accept_i),
    .pop_i   (pop_i),
    .free_o  (free_o),
    .count_o (count_o)
  );

  initial assume (!rst_ni);

  logic [GhostWidth-1:0] items_d, items_q;
  logic                  popped_q;  // a pop without an accept last cycle
  assign items_d = items_q + GhostWidth'(accept_i) - GhostWidth'(pop_i);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      items_q  <= '0;
      popped_q <= 1'b0;
    end else begin
      items_q  <= items_d;
      popped_q <= pop_i & ~accept_i;
    end
  end

  always_comb begin
    if (rst_ni) begin
      assume (!accept_i || free_o);
      assume (!pop_i || items_q != '0 || accept_i);
    end
  end

  always_comb begin
    if (rst_ni) begin
      // credits in use = items held, never above Depth, never below zero
      a_count_ghost: assert (GhostWidth'(count_o) == items_q);
      a_count_bound: assert (items_q <= GhostWidth'(Depth));
      // the credit invariant: free credits + items in flight = Depth
      a_invariant:   assert (GhostWidth'(Depth) - GhostWidth'(count_o) + items_q ==
                             GhostWidth'(Depth));
      // a credit is free exactly when fewer than Depth items are held, so a
      // pop's credit is usable on the next cycle and none is lost
      a_free:        assert (free_o == (items_q < GhostWidth'(Depth)));
      a_pop_frees:   assert (!popped_q || free_o);
    end
  end
  // Reachability (scripts/formal runs these as covers): the assumptions
  // leave the corners the properties are about reachable, so no proof above
  // holds only because the harness never gets there.
  always_comb begin
    if (rst_ni) begin
      c_all_used:  cover (items_q == GhostWidth'(Depth) && pop_i);
      c_reused:    cover (popped_q && accept_i && items_q == GhostWidth'(Depth - 1));
      c_both:      cover (accept_i && pop_i && items_q != '0);
    end
  end

endmodule
