// decas_gov_stop -- the feed governor's stop ahead of an underrun (docs/governor.md 3.3).
//
// Keeps, with adders only, what the governor needs to slow down in time when the queue runs
// dry: the remaining length R of every segment the card holds whole (i_ahead: the running sum
// of the L of the segments committed to the queue with their whole image, minus Sa, the running
// sum of the L of those activated; Ra: the L of the activated ones minus their charges), and the
// distance D the
// tool still covers if V ramps down by a from now on (D = V + (V - a) + ... : V + a adds the new
// V, V - a takes the old one off). o_stop is registered: D >= R 2^SH - B, i.e. the budget still
// to be granted before the last queued segment ends is within the stopping distance. While
// o_stop is high the governor's target is 0 as long as D is above the floor (o_stop_down) and
// its normal target below it, so that V ends near the floor speed (D about 2^FLOOR_LOG2 norm
// units) instead of 0, where the budget could run out before the end.
//
// D counts in units of 2^-STOP_SHIFT norm units: up steps add ceil(V' / 2^(SH-STOP_SHIFT)), a
// down step by a takes floor(V / 2^(SH-STOP_SHIFT)) off, a partial step (the ramp ending at its
// target) changes nothing when V falls and adds as an up step when it rises, and V' = 0 clears
// it: D is never below the true stopping distance.
//
// Parameters:
//   AXES   the governor's AXES (widths of V, B and c)
//   M_MAX  the core's M_MAX (the width of a segment's length L)
// Derived (decas_gov_widths.vh): LW = M_MAX + CF + AXES + 1 (L < 2^M_MAX c_max), RW = LW + STOP_AHEAD_LOG2,
// DW = RW + STOP_SHIFT + 1 (saturating; a saturated D stops at once).
`default_nettype none
`include "decas_defs.vh"

module decas_gov_stop #(
    parameter integer AXES  = 3,
    parameter integer M_MAX = 20
) (
    input  wire              i_clk,
    input  wire              i_reset,
    // the governor's state of this clock (at most one of them high; none while warming up)
    input  wire              i_hold,
    input  wire              i_idle,
    input  wire              i_running,
    input  wire              i_take,        // the pending profile becomes active at this edge
    input  wire [M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES:0] i_pending_len,  // the pending profile's L
    input  wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+1:0] i_charge,       // charged at this edge (0 unless running and F[P])
    input  wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_BUDGET_SHIFT-1:0] i_v,       // V
    input  wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_BUDGET_SHIFT-1:0] i_v_next,  // V after the edge (when running)
    input  wire              i_ramp_down,   // V' = V - a
    input  wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+$clog2(1 + (AXES-1)*`DECAS_GOV_CORDIC_STAGES + 2):0] i_b_hi,  // floor(B / 2^SH), signed
    input  wire [M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_STOP_AHEAD_LOG2:0] i_ahead,  // running sum of the L of the whole segments queued (mod 2^RW)
    output wire              o_stop,        // registered: stop ahead of the queue's end
    output wire              o_stop_down    // o_stop and D above the floor: the target is 0
);
    localparam integer CF = `DECAS_GOV_NORM_FRAC_BITS;
    localparam integer SH = `DECAS_GOV_BUDGET_SHIFT;
    localparam integer DS = `DECAS_GOV_STOP_SHIFT;
    localparam integer VW = CF + AXES + SH;
    localparam integer NW = CF + AXES + 2;
    localparam integer HW = VW + $clog2(1 + (AXES - 1) * `DECAS_GOV_CORDIC_STAGES + 2) + 1 - SH;
`include "decas_gov_widths.vh"   // LW, RW
    localparam integer DW /*verilator public*/ = RW + DS + 1;
    localparam integer UW = VW - (SH - DS);    // V in D's units
    localparam integer XW = DW + 3;            // the stop compare, signed

    generate
        if (SH <= DS || UW >= DW || HW >= RW || NW >= RW) begin : g_bad_widths
            $error("decas_gov_stop: the widths of docs/governor.md 3.3 do not fit the constants");
            decas_illegal_gov_stop_widths u_illegal ();
        end
    endgenerate

    reg  [RW-1:0] r_ra;    // Ra: L of the activated segments minus their charges
    reg  [RW-1:0] r_sa;    // Sa: running sum of the L of the activated segments (mod 2^RW)
    reg  [DW-1:0] r_dist;  // D
    reg           r_stop;

    // Ra after the edge: idle drops the charges still in flight with F; a take adds the new L
    wire [RW:0]   ra_charged = {1'b0, r_ra} - {{(RW+1-NW){1'b0}}, i_charge};
    wire [RW-1:0] ra_kept    = i_idle ? {RW{1'b0}} : i_running ? (ra_charged[RW] ? {RW{1'b0}} : ra_charged[RW-1:0]) : r_ra;
    wire [RW-1:0] ra_next    = ra_kept + (i_take ? {{(RW-LW){1'b0}}, i_pending_len} : {RW{1'b0}});

    // D after the edge
    wire [UW-1:0] v_floor = i_v[VW-1:SH-DS];
    wire [UW-1:0] v_next_ceil_low = i_v_next[VW-1:SH-DS];
    wire [UW:0]   v_next_ceil = {1'b0, v_next_ceil_low} + {{UW{1'b0}}, |i_v_next[SH-DS-1:0]};
    wire [DW:0]   dist_up   = {1'b0, r_dist} + {{(DW-UW){1'b0}}, v_next_ceil};
    wire [DW:0]   dist_down = {1'b0, r_dist} - {{(DW+1-UW){1'b0}}, v_floor};
    wire [DW-1:0] dist_next = i_idle ? {DW{1'b0}}
                            : !i_running ? r_dist
                            : i_v_next == {VW{1'b0}} ? {DW{1'b0}}
                            : i_v_next > i_v ? (dist_up[DW] ? {DW{1'b1}} : dist_up[DW-1:0])
                            : i_ramp_down ? (dist_down[DW] ? {DW{1'b0}} : dist_down[DW-1:0])
                            : r_dist;

    // stop: D + floor(B / 2^SH) 2^DS >= (ahead - Sa + Ra) 2^DS, from this clock's values
    // (B in D's units rounded down: the stop comes no later than with B exact)
    wire [RW-1:0]        queued = i_ahead - r_sa;   // L of the whole segments queued, not activated
    wire signed [XW-1:0] need = $signed({{(XW-RW){1'b0}}, queued})
                              + $signed({{(XW-RW){1'b0}}, r_ra});
    wire signed [XW-1:0] have = $signed({{(XW-DW){1'b0}}, r_dist})
                              + $signed({{(XW-HW-DS){i_b_hi[HW-1]}}, i_b_hi, {DS{1'b0}}});
    wire signed [XW-1:0] need_w = need <<< DS;
    wire stop_next = r_dist == {DW{1'b1}} || have >= need_w;

    localparam [DW-1:0] FLOOR = {{(DW-1){1'b0}}, 1'b1} << (`DECAS_GOV_STOP_FLOOR_LOG2 + DS);

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_ra   <= {RW{1'b0}};
            r_sa   <= {RW{1'b0}};
            r_dist <= {DW{1'b0}};
            r_stop <= 1'b0;
        end else begin
            if (i_take) r_sa <= r_sa + {{(RW-LW){1'b0}}, i_pending_len};
            if (!i_hold) begin
                r_ra   <= ra_next;
                r_dist <= dist_next;
            end else if (i_take) begin
                r_ra   <= r_ra + {{(RW-LW){1'b0}}, i_pending_len};
            end
            r_stop <= stop_next;
        end
    end
    assign o_stop      = r_stop;
    assign o_stop_down = r_stop & (r_dist > FLOOR);

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job gov_stop): with free inputs (one governor state at
    // a time), D and Ra never wrap, idle clears both, V' = 0 clears D, the stop is the registered
    // compare, and the target's 0 (o_stop_down) comes only with the stop.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
`ifdef DECAS_FORMAL_GOV_STOP
    always @(*) if (!f_past_valid) assume(i_reset);
    always @(*) assume({2'b00, i_hold} + {2'b00, i_idle} + {2'b00, i_running} <= 3'd1);
`endif
    always @(*) if (o_stop_down) assert(o_stop);
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        assert(r_stop == $past(stop_next));
        if (!$past(i_hold) && $past(i_idle)) begin
            assert(r_dist == {DW{1'b0}});
            assert(r_ra == ($past(i_take) ? {{(RW-LW){1'b0}}, $past(i_pending_len)} : {RW{1'b0}}));
        end
        if (!$past(i_hold) && $past(i_running)) begin
            if ($past(i_v_next) == {VW{1'b0}}) assert(r_dist == {DW{1'b0}});
            else if ($past(i_v_next) > $past(i_v)) assert(r_dist >= $past(r_dist));   // saturates, never wraps
            else assert(r_dist <= $past(r_dist));                                   // stops at 0, never wraps
            if (!$past(i_take)) assert(r_ra <= $past(r_ra));                       // the charge stops at 0
        end
        if ($past(i_hold) && !$past(i_take)) assert(r_ra == $past(r_ra) && r_dist == $past(r_dist));
    end
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset))
        assert(r_sa == $past(r_sa) + ($past(i_take) ? {{(RW-LW){1'b0}}, $past(i_pending_len)} : {RW{1'b0}}));
    always @(posedge i_clk) if (f_past_valid && $past(i_reset)) assert(r_ra == {RW{1'b0}} && r_sa == {RW{1'b0}} && r_dist == {DW{1'b0}} && !r_stop);
    always @(posedge i_clk) if (f_past_valid) cover(o_stop_down);
`endif
endmodule

`default_nettype wire
