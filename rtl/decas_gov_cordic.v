// decas_gov_cordic -- one vectoring CORDIC of the feed governor's norm (docs/governor.md,
// section 2 "The norm pipeline", step 3).
//
// STAGES registered stages i = 0 .. STAGES-1 on W-bit signed (x, y); stage i computes from the
// previous stage's registers (stage 0 from i_x, i_y):
//   y >= 0:  (x, y) <- (x + (y >>> i), y - (x >>> i))
//   y <  0:  (x, y) <- (x - (y >>> i), y + (x >>> i))
// (>>> arithmetic shift, i.e. floor). o_x is stage STAGES-1's x: K |(i_x, i_y)| (times the
// residual angle's cosine), K = prod_{i<STAGES} sqrt(1 + 2^-2i), STAGES clocks after i_x, i_y.
// Only constant shifts and adders: no multiplier.
//
// Interface rule: i_x >= 0 (the norm feeds a non-negative x; inside decas_gov_norm this is an
// assertion). With 0 <= i_x, |i_y| < 2^(W-3) no register overflows and x >= 0 at every stage
// (formal job gov_cordic).
//
// Parameters:
//   W       width of the signed x and y registers (>= 4)
//   STAGES  number of rotations (1 .. W-1: a shift by W-1 or more would only leave the sign)
`default_nettype none

module decas_gov_cordic #(
    parameter integer W      = 25,  // signed width of x and y
    parameter integer STAGES = 8    // rotations = pipeline stages = latency in clocks
) (
    input  wire                i_clk,
    input  wire                i_reset,  // synchronous: clears every stage
    input  wire signed [W-1:0] i_x,      // >= 0
    input  wire signed [W-1:0] i_y,      // any sign
    output wire signed [W-1:0] o_x,      // registered: x after the last stage
    output wire signed [W-1:0] o_x_next  // the value o_x takes at the next clock edge (combinational)
`ifdef FORMAL
    ,
    output wire                f_bounded // formal only: the input and every stage's input obeyed the bound
`endif
);
    generate
        if (W < 4) begin : g_bad_w
            $error("decas_gov_cordic: W must be >= 4");
            decas_illegal_parameter_gov_cordic_W u_illegal ();
        end
        if (STAGES < 1 || STAGES > W - 1) begin : g_bad_stages
            $error("decas_gov_cordic: STAGES must be 1 .. W-1");
            decas_illegal_parameter_gov_cordic_STAGES u_illegal ();
        end
    endgenerate

    // Stage i's registers; (x_in, y_in) of stage i are stage i-1's registers.
    wire signed [W-1:0] stage_x [0:STAGES];
    wire signed [W-1:0] stage_y [0:STAGES];
    assign stage_x[0] = i_x;
    assign stage_y[0] = i_y;

    genvar i;
    generate
        for (i = 0; i < STAGES; i = i + 1) begin : g_stage
            reg signed [W-1:0] r_x;
            reg signed [W-1:0] r_y;
            wire signed [W-1:0] x_in = stage_x[i];
            wire signed [W-1:0] y_in = stage_y[i];
            wire signed [W-1:0] x_sh = x_in >>> i;
            wire signed [W-1:0] y_sh = y_in >>> i;
            // One adder per register: a - b = a + ~b + 1, the +1 as the carry into an extra low
            // bit ({a, 1} + {b', c} has carry c into bit 1), so add and subtract share it.
            wire neg = y_in[W-1];
            wire [W:0] x_sum = {x_in, 1'b1} + {(neg ? ~y_sh : y_sh), neg};    // x -+ (y >>> i)
            wire [W:0] y_sum = {y_in, 1'b1} + {(neg ? x_sh : ~x_sh), ~neg};   // y +- (x >>> i)
            wire signed [W-1:0] x_next = i_reset ? {W{1'b0}} : x_sum[W:1];
            wire signed [W-1:0] y_next = i_reset ? {W{1'b0}} : y_sum[W:1];
            /* verilator lint_off UNUSEDSIGNAL */ // the extra low bits only carry the +1
            wire unused_low = x_sum[0] ^ y_sum[0];
            /* verilator lint_on UNUSEDSIGNAL */
            always @(posedge i_clk) begin
                r_x <= x_next;
                r_y <= y_next;
            end
            assign stage_x[i + 1] = r_x;
            assign stage_y[i + 1] = r_y;
        end
    endgenerate
    assign o_x      = stage_x[STAGES];
    assign o_x_next = g_stage[STAGES-1].x_next;

    /* verilator lint_off UNUSEDSIGNAL */ // the last stage's y (the residual) is not needed
    wire signed [W-1:0] unused_last_y = stage_y[STAGES];
    /* verilator lint_on UNUSEDSIGNAL */

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md). DECAS_FORMAL_GOV_CORDIC: this module is the top under
    // test; its input bound is assumed only then. Inside decas_gov_norm the interface rule
    // (i_x >= 0) is asserted.
`ifdef DECAS_FORMAL_GOV_CORDIC
`define DECAS_GC_ASSUME assume
`else
`define DECAS_GC_ASSUME assert
`endif
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (f_past_valid && !i_reset) `DECAS_GC_ASSUME(!i_x[W-1]);

`ifdef DECAS_FORMAL_GOV_CORDIC
    always @(*) if (!f_past_valid) assume(i_reset);
`endif
    // The input bound 0 <= i_x, |i_y| < 2^(W-3): assumed when this module is the top; inside
    // decas_gov_norm it holds for the first CORDIC (x_0, x_1 < 2^(CF+1) <= 2^(W-3)). f_inb[i]:
    // the input that stage i now holds was bounded (or the stage was reset), so the stage
    // invariants below are inductive wherever the inputs obey the bound.
    localparam signed [W:0] F_IN_LIMIT = {{2{1'b0}}, 1'b1, {(W-2){1'b0}}} >>> 1;  // 2^(W-3)
    wire signed [W:0] f_ix = i_x;
    wire signed [W:0] f_iy = i_y;
    wire f_in_bounded = f_ix >= 0 && f_ix < F_IN_LIMIT && f_iy < F_IN_LIMIT && -f_iy < F_IN_LIMIT;
`ifdef DECAS_FORMAL_GOV_CORDIC
    always @(*) if (!i_reset) assume(f_in_bounded);
`endif
    reg [STAGES-1:0] f_inb;
    assign f_bounded = f_in_bounded && (&f_inb);
    integer f_s;
    always @(posedge i_clk) begin
        f_inb[0] <= i_reset | f_in_bounded;
        for (f_s = 1; f_s < STAGES; f_s = f_s + 1) f_inb[f_s] <= i_reset | f_inb[f_s - 1];
    end
    // Per-stage bounds (sufficient, not tight): after stage 0 x <= 2^(W-2), |y| <= 2^(W-3);
    // stage i adds at most (|y| >> i) + 1 to x, and |y| stays <= max(|y|, x >> i) + 1.
    function [W+1:0] f_xb;  // bound on x after stage st
        input integer st;
        integer k;
        reg [W+1:0] xb, yb, t;
        begin
            xb = {{2{1'b0}}, 1'b1, {(W-1){1'b0}}} >> 1;  // 2^(W-2)
            yb = {{2{1'b0}}, 1'b1, {(W-1){1'b0}}} >> 2;  // 2^(W-3)
            for (k = 1; k <= st; k = k + 1) begin
                t  = (yb >> k) + 1'b1;
                yb = ((xb >> k) > yb ? (xb >> k) : yb) + 1'b1;
                xb = xb + t;
            end
            f_xb = xb;
        end
    endfunction
    function [W+1:0] f_yb;  // bound on |y| after stage st
        input integer st;
        integer k;
        reg [W+1:0] xb, yb, t;
        begin
            xb = {{2{1'b0}}, 1'b1, {(W-1){1'b0}}} >> 1;
            yb = {{2{1'b0}}, 1'b1, {(W-1){1'b0}}} >> 2;
            for (k = 1; k <= st; k = k + 1) begin
                t  = (yb >> k) + 1'b1;
                yb = ((xb >> k) > yb ? (xb >> k) : yb) + 1'b1;
                xb = xb + t;
            end
            f_yb = yb;
        end
    endfunction
    generate
        for (i = 0; i < STAGES; i = i + 1) begin : g_formal_stage
            wire signed [W+1:0] f_x  = g_stage[i].r_x;
            wire signed [W+1:0] f_y  = g_stage[i].r_y;
            wire signed [W+1:0] f_ay = f_y < 0 ? -f_y : f_y;
            always @(*) if (f_past_valid && f_inb[i]) begin
                // x >= 0 at every stage, and the bounds that keep the registers from wrapping
                assert(f_x >= 0);
                assert(f_x <= $signed(f_xb(i)) && f_ay <= $signed(f_yb(i)));
            end
            // the bounds are representable: 2^(W-1) > x
            always @(*) assert(f_xb(i) < ({{2{1'b0}}, 1'b1, {(W-1){1'b0}}}));
            if (i > 0) begin : g_grow
                // x never decreases from stage to stage (the rotation only adds |y| >> i)
                always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && f_inb[i])
                    assert(g_stage[i].r_x >= $past(g_stage[i-1].r_x));
            end
        end
    endgenerate
`ifdef DECAS_FORMAL_GOV_CORDIC
    always @(*) if (f_past_valid) cover(o_x > 0 && g_stage[0].r_y != 0);
`endif
`undef DECAS_GC_ASSUME
`endif
endmodule

`default_nettype wire
