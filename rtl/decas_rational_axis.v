// decas_rational_axis -- one axis of a rational core (docs/algorithm.md 7.1, 7.4).
//
// Registers T_0 .. T_N, the forward differences of Y - p V at the axis position p (WR bits each,
// held modulo 2^WR), loaded in parallel from the segment image at activation. With the shared
// V'_t of decas_rational_weight, per iteration (all from the old values):
//   1. advance at fixed p:  T'_t = T_t + T_{t+1} (t < N), T'_N = T_N
//   2. the step e:          +1 if T'_0 >= V'_0, -1 if T'_0 < 0, else 0
//   3. move p by e:         T_t <- T'_t - e V'_t (t = 0 .. N)
// The fault test of 7.4 (combinational, before the iteration): V'_0 > 0 and
// -V'_0 <= T'_0 < 2 V'_0, on the registers read as signed WR-bit numbers and computed two bits
// wider, so no comparison wraps. o_fault is high when the test fails; then o_step is low and an
// i_iter leaves every register unchanged (the core also stops iterating: DECAS_FAULT_RATIONAL).
// o_step/o_dir are combinational from the registers and V'_t: the core registers them at the
// iteration's edge. Lower segment degrees need nothing here: their image has zeros above d.
//
// Parameters (the core derives them, docs/algorithm.md 7.4):
//   N    scale degree (the core's DEGREE): registers T_0 .. T_N
//   WR   register width, S + WEIGHT_BITS + 3 with S = N*M_MAX + FRAC_BITS
`default_nettype none

module decas_rational_axis #(
    parameter integer N  = 3,    // scale degree (DEGREE)
    parameter integer WR = 102   // register width (3*20 + 8 + 31 + 3 for the (3,3,20) core, F = 8)
) (
    input  wire                 i_clk,
    input  wire                 i_reset,   // synchronous: clears the registers
    input  wire                 i_load,    // load i_init (activation of a segment)
    input  wire                 i_iter,    // perform one iteration (ignored when i_load or o_fault)
    input  wire [(N+1)*WR-1:0]  i_init,    // T_t at [t*WR +: WR]
    input  wire [(N+1)*WR-1:0]  i_v_next,  // V'_t of the shared weight cascade, at [t*WR +: WR]
    output wire                 o_step,    // this iteration steps the axis (never with o_fault)
    output wire                 o_dir,     // 1 = negative direction (e = -1; only with o_step)
    output wire                 o_fault,   // the fault test fails: the iteration must not be performed
    output wire [(N+1)*WR-1:0]  o_t        // T_t as held, at [t*WR +: WR]
);
    generate
        if (N < 1 || WR < 3) begin : g_bad_params
            $error("decas_rational_axis: N must be >= 1 and WR >= 3");
            decas_illegal_parameter_rational_axis u_illegal ();
        end
    endgenerate

    // ---- step 1: T'_t
    wire [(N+1)*WR-1:0] t_next;
    genvar t;
    generate
        for (t = 0; t <= N; t = t + 1) begin : g_adv
            if (t < N) begin : g_add
                assign t_next[t*WR +: WR] = o_t[t*WR +: WR] + o_t[(t+1)*WR +: WR];
            end else begin : g_const
                assign t_next[t*WR +: WR] = o_t[t*WR +: WR];
            end
        end
    endgenerate

    // ---- step 2 and the fault test, two bits wider than the registers (signed)
    localparam integer CW = WR + 2;
    wire [WR-1:0] t0 = t_next[0 +: WR];
    wire [WR-1:0] v0 = i_v_next[0 +: WR];
    wire [CW-1:0] t0_wide = {{2{t0[WR-1]}}, t0};
    wire [CW-1:0] v0_wide = {{2{v0[WR-1]}}, v0};
    wire [CW-1:0] t0_minus_v0  = t0_wide - v0_wide;
    wire [CW-1:0] t0_plus_v0   = t0_wide + v0_wide;
    wire [CW-1:0] t0_minus_2v0 = t0_wide - {v0_wide[CW-2:0], 1'b0};
    wire v0_positive = ~v0[WR-1] & (|v0);
    wire up   = ~t0_minus_v0[CW-1];   // T'_0 >= V'_0: e = +1
    wire down = t0[WR-1];             // T'_0 < 0:     e = -1
    assign o_fault = ~v0_positive | t0_plus_v0[CW-1] | ~t0_minus_2v0[CW-1];
    assign o_step  = (up | down) & ~o_fault;
    assign o_dir   = down & ~o_fault;

    // ---- step 3: T_t <- T'_t - e V'_t (a multiplexer and a carry-in, no product)
    generate
        for (t = 0; t <= N; t = t + 1) begin : g_t
            reg [WR-1:0] r;
            assign o_t[t*WR +: WR] = r;
            wire [WR-1:0] v_t = i_v_next[t*WR +: WR];
            wire [WR-1:0] correction = up ? ~v_t : (down ? v_t : {WR{1'b0}});
            wire [WR-1:0] moved = t_next[t*WR +: WR] + correction + {{(WR-1){1'b0}}, up};
            always @(posedge i_clk) begin
                if (i_reset)                 r <= {WR{1'b0}};
                else if (i_load)             r <= i_init[t*WR +: WR];
                else if (i_iter && !o_fault) r <= moved;
            end
        end
    endgenerate

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job rational_axis_*). DECAS_FORMAL_RATIONAL_AXIS: this
    // module is the top; then its inputs are free except for a reset first.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
`ifdef DECAS_FORMAL_RATIONAL_AXIS
    always @(*) if (!f_past_valid) assume(i_reset);
`endif
    wire signed [CW-1:0] f_t0  = $signed(t0_wide);
    wire signed [CW-1:0] f_v0  = $signed(v0_wide);
    wire signed [WR-1:0] f_rem = $signed(o_t[0 +: WR]);   // T_0 as held

    // The step follows the test of 7.1 exactly, and never comes with a fault.
    always @(*) begin
        if (o_fault) assert(!o_step && !o_dir);
        if (!o_fault) begin
            assert(f_v0 > 0 && f_t0 >= -f_v0 && f_t0 < 2 * f_v0);  // the test passed
            assert(o_step == (f_t0 >= f_v0 || f_t0 < 0));
            assert(o_dir == (f_t0 < 0));
        end
        if (o_fault) assert(!(f_v0 > 0 && f_t0 >= -f_v0 && f_t0 < 2 * f_v0));
        if (o_dir) assert(o_step);
    end
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !$past(i_load)) begin
        // After an iteration that passed the test, 0 <= T_0 < V'_0: the remainder of the new
        // position (docs/algorithm.md 7.1: 0 <= R < V holds again), whatever the step was.
        if ($past(i_iter) && !$past(o_fault)) begin
            assert(f_rem >= 0);
            assert($signed({{2{f_rem[WR-1]}}, f_rem}) < $past(f_v0));
        end
        // No iteration on a fault, and none without i_iter: the registers keep their values.
        if (!$past(i_iter) || $past(o_fault)) assert(o_t == $past(o_t));
    end
    always @(posedge i_clk) if (f_past_valid && $past(i_reset)) assert(o_t == {((N+1)*WR){1'b0}});
    // Per register: the update of step 3 (no carries between the WR-bit fields).
    generate
        for (t = 0; t <= N; t = t + 1) begin : g_formal_update
            always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !$past(i_load)
                                        && $past(i_iter) && !$past(o_fault)) begin
                if ($past(up))        assert(o_t[t*WR +: WR] == $past(t_next[t*WR +: WR] - i_v_next[t*WR +: WR]));
                else if ($past(down)) assert(o_t[t*WR +: WR] == $past(t_next[t*WR +: WR] + i_v_next[t*WR +: WR]));
                else                  assert(o_t[t*WR +: WR] == $past(t_next[t*WR +: WR]));
            end
        end
    endgenerate
    always @(*) if (f_past_valid && !i_reset) begin
        cover(o_step && !o_dir);
        cover(o_step && o_dir);
        cover(o_fault);
    end
`endif
endmodule

`default_nettype wire
