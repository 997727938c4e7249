// decas_paper_integrator -- one DDA integrator (r, k) of the paper mode (docs/algorithm.md 3).
//
// Accumulator A (AW = M_MAX bits, unsigned, modulo 2^m) and integrand Y (loaded as YW = M_MAX+2
// bits, two's complement, sign-extended into a YRW-bit register: YRW leaves room for
// 2^M_MAX + 2R, so that the update of a value that passed the check cannot wrap). One iteration, from the old values:
//   sum = A + Y;  q = -1 if sum < 0, +1 if sum >= 2^m (not negative and bit m set), else 0;
//   A <- sum & (2^m - 1);
//   Y <- Y + R*(q_{k+1}^{R-1} - q_k^{R-1})      (R >= 2; level 1 integrands are constant).
// o_pos/o_neg (q = +1 / -1) are combinational from the registers. At activation A is loaded
// with 2^(m-1) (i_a_init, shared by all integrators) and Y with the image value.
// o_over: the iteration's update makes |Y| > 2^m (only for R >= 2; the core gates and
// registers it into the sticky fault flag).
//
// Parameters:
//   R      level r of the integrator (1 .. DEGREE); the integrand correction is R times the
//          parents' pulse difference (a constant: a 5-way choice of constants, no multiplier)
//   M_MAX  largest m; AW = M_MAX, YW = M_MAX + 2
//   YRW    integrand register width; at least YW and 2^M_MAX + 2R <= 2^(YRW-1) - 1
`default_nettype none
`include "decas_defs.vh"

module decas_paper_integrator #(
    parameter integer R     = 1,   // level r
    parameter integer M_MAX = 20,  // largest m
    parameter integer YRW   = 22   // integrand register width
) (
    input  wire                i_clk,
    input  wire                i_reset,      // synchronous: clears A and Y
    input  wire                i_load,       // activation: A <- i_a_init, Y <- i_y_init
    input  wire                i_iter,       // one iteration (ignored when i_load)
    input  wire [M_MAX-1:0]    i_a_init,     // 2^(m-1) of the segment being activated
    input  wire [M_MAX+1:0]    i_y_init,     // Y(0) from the image
    input  wire [M_MAX:0]      i_m_onehot,   // bit m set (active segment)
    input  wire [M_MAX+1:0]    i_mask,       // 2^m - 1, zero-extended (active segment)
    input  wire                i_lo_pos,     // parent (R-1, k):   q = +1
    input  wire                i_lo_neg,     // parent (R-1, k):   q = -1
    input  wire                i_hi_pos,     // parent (R-1, k+1): q = +1
    input  wire                i_hi_neg,     // parent (R-1, k+1): q = -1
    output wire                o_pos,        // this iteration's pulse is +1
    output wire                o_neg,        // this iteration's pulse is -1
    output wire                o_over        // the update makes |Y| > 2^m
);
    localparam integer AW = M_MAX;      // accumulator width
    localparam integer YW = M_MAX + 2;  // integrand width in the image
    localparam integer SW = YRW + 1;    // sum width: 0 <= A < 2^M_MAX plus any YRW-bit Y

    generate
        if (R < 1 || R > `DECAS_MAX_DEGREE || M_MAX < `DECAS_MIN_M || M_MAX > `DECAS_CORE_MAX_M
            || YRW < YW || YRW > 32 || (1 << M_MAX) + 2 * R > (1 << (YRW - 1)) - 1) begin : g_bad_params
            $error("decas_paper_integrator: R (1 .. DECAS_MAX_DEGREE), M_MAX (DECAS_MIN_M .. DECAS_CORE_MAX_M) or YRW out of range");
            decas_illegal_parameter_paper_integrator u_illegal ();
        end
    endgenerate

    reg [AW-1:0] r_a;
    reg [YRW-1:0] r_y;

    // The image's YW-bit values, sign- (Y) and zero-extended (mask) to the register width.
    wire [YRW-1:0] y_init_ext;
    wire [YRW-1:0] mask_ext;
    generate
        if (YRW > YW) begin : g_extend
            assign y_init_ext = {{(YRW-YW){i_y_init[YW-1]}}, i_y_init};
            assign mask_ext   = {{(YRW-YW){1'b0}}, i_mask};
        end else begin : g_same
            assign y_init_ext = i_y_init;
            assign mask_ext   = i_mask;
        end
    endgenerate

    wire [SW-1:0] sum = {{(SW-AW){1'b0}}, r_a} + {{(SW-YRW){r_y[YRW-1]}}, r_y};
    wire          neg = sum[SW-1];
    wire          bit_m;
    decas_bit_select #(.WIDTH(M_MAX + 1)) u_bit_m (
        .i_bits  (sum[M_MAX:0]),
        .i_onehot(i_m_onehot),
        .o_bit   (bit_m)
    );
    assign o_pos = ~neg & bit_m;
    assign o_neg = neg;
    wire [AW-1:0] a_next = sum[AW-1:0] & i_mask[AW-1:0];

    // Level 1: the integrand is constant and nothing is checked. Level >= 2: the correction
    // R*(q_hi - q_lo), q_hi - q_lo in -2 .. 2, is a choice among constants.
    wire [YRW-1:0] y_next;
    generate
        if (R >= 2) begin : g_update
            localparam [31:0] C1_32 = R;       // R   (YRW <= 32)
            localparam [31:0] C2_32 = 2 * R;   // 2R
            localparam [YRW-1:0] C1 = C1_32[YRW-1:0];
            localparam [YRW-1:0] C2 = C2_32[YRW-1:0];
            localparam [YRW-1:0] Z  = {YRW{1'b0}};
            reg [YRW-1:0] corr;
            always @(*) begin
                case ({i_hi_pos, i_hi_neg, i_lo_pos, i_lo_neg})
                    4'b1001: corr = C2;         // +1 - (-1)
                    4'b1000: corr = C1;         // +1 - 0
                    4'b0001: corr = C1;         //  0 - (-1)
                    4'b0110: corr = Z - C2;     // -1 - (+1)
                    4'b0100: corr = Z - C1;     // -1 - 0
                    4'b0010: corr = Z - C1;     //  0 - (+1)
                    default: corr = Z;          // equal pulses
                endcase
            end
            assign y_next = r_y + corr;

            // |y_next| > 2^m: for y >= 0, a bit above m is set, or bit m and a bit below m;
            // for y < 0, y < -2^m, i.e. ~y = -y-1 >= 2^m: a bit of ~y at or above m is set.
            wire [YRW-1:0] onehot_ext    = {{(YRW-M_MAX-1){1'b0}}, i_m_onehot};
            wire [YRW-1:0] above_m       = ~(mask_ext | onehot_ext);       // bits m+1 ..
            wire [YRW-1:0] at_or_above_m = ~mask_ext;                      // bits m ..
            wire over_p = (|(y_next & above_m))
                        | ((|(y_next[M_MAX:0] & i_m_onehot)) & (|(y_next & mask_ext)));
            wire over_n = |(~y_next & at_or_above_m);
            assign o_over = y_next[YRW-1] ? over_n : over_p;
        end else begin : g_const
            assign y_next = r_y;
            assign o_over = 1'b0;
            // Level 1 has no parents that move: the parent inputs are not used.
            /* verilator lint_off UNUSEDSIGNAL */ // level 1: parent pulses and the mask's top bits are not used
            wire unused_parents = &{1'b0, i_lo_pos, i_lo_neg, i_hi_pos, i_hi_neg, mask_ext};
            /* verilator lint_on UNUSEDSIGNAL */
        end
    endgenerate

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_a <= {AW{1'b0}};
            r_y <= {YRW{1'b0}};
        end else if (i_load) begin
            r_a <= i_a_init;
            r_y <= y_init_ext;
        end else if (i_iter) begin
            r_a <= a_next;
            r_y <= y_next;
        end
    end
endmodule

`default_nettype wire
