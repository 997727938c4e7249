// decas_rational_weight -- the shared weight cascade of a rational core (docs/algorithm.md 7.1).
//
// Registers V_0 .. V_N (the forward differences of V(j) = 2^(F+1) W^(j), WR bits each, held
// modulo 2^WR as 7.4 allows), loaded in parallel from the segment image at activation. The
// advanced values V'_t = V_t + V_{t+1} (t < N), V'_N = V_N are combinational outputs: every axis
// of the core (decas_rational_axis) reads V'_0 for its step decision and fault test and V'_t for
// its update. One iteration (i_iter) sets V_t <- V'_t. V does not depend on the position, so one
// copy serves all axes.
//
// Parameters (the core derives them, docs/algorithm.md 7.4):
//   N    scale degree (the core's DEGREE): registers V_0 .. V_N
//   WR   register width, S + WEIGHT_BITS + 3 with S = N*M_MAX + FRAC_BITS
`default_nettype none

module decas_rational_weight #(
    parameter integer N  = 3,    // scale degree (DEGREE)
    parameter integer WR = 102   // register width (3*20 + 8 + 31 + 3 for the (3,3,20) core, F = 8)
) (
    input  wire                 i_clk,
    input  wire                 i_reset,   // synchronous: clears the registers
    input  wire                 i_load,    // load i_init (activation of a segment)
    input  wire                 i_iter,    // perform one iteration (ignored when i_load)
    input  wire [(N+1)*WR-1:0]  i_init,    // V_t at [t*WR +: WR]
    output wire [(N+1)*WR-1:0]  o_v,       // V_t as held, at [t*WR +: WR]
    output wire [(N+1)*WR-1:0]  o_v_next   // V'_t at [t*WR +: WR] (combinational)
);
    generate
        if (N < 1 || WR < 3) begin : g_bad_params
            $error("decas_rational_weight: N must be >= 1 and WR >= 3");
            decas_illegal_parameter_rational_weight u_illegal ();
        end
    endgenerate

    genvar t;
    generate
        for (t = 0; t <= N; t = t + 1) begin : g_v
            reg [WR-1:0] r;
            assign o_v[t*WR +: WR] = r;
            if (t < N) begin : g_add
                assign o_v_next[t*WR +: WR] = r + o_v[(t+1)*WR +: WR];
            end else begin : g_const
                assign o_v_next[t*WR +: WR] = r;
            end
            always @(posedge i_clk) begin
                if (i_reset)     r <= {WR{1'b0}};
                else if (i_load) r <= i_init[t*WR +: WR];
                else if (i_iter) r <= o_v_next[t*WR +: WR];
            end
        end
    endgenerate

`ifdef FORMAL
    // The advance is V'_t = V_t + V_{t+1} (mod 2^WR), and an iteration makes it the new V_t.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !$past(i_load)) begin
        if ($past(i_iter)) assert(o_v == $past(o_v_next));
        else               assert(o_v == $past(o_v));
    end
    always @(posedge i_clk) if (f_past_valid && $past(i_reset)) assert(o_v == {((N+1)*WR){1'b0}});
`endif
endmodule

`default_nettype wire
