// decas_step_stage -- the step/dir output stage of the motion card (docs/card.md, "Step/dir
// output stage").
//
// Takes the steps of one interpolator iteration at a time (valid/ready) and turns them into
// step and direction pins that never break the per-axis timing the host sets, in clock cycles:
//   step length  the step pin is active for exactly STEP_LEN cycles (0 counts as 1)
//   step space   it is inactive for at least STEP_SPACE cycles between pulses (0 counts as 1)
//   dir setup    the dir pin is stable for at least DIR_SETUP cycles before a step's active
//                edge (at least 1: the pin never changes at the edge where a pulse starts)
//   dir hold     the dir pin is stable for at least DIR_HOLD cycles after a pulse ends
// When an axis cannot start its pulse yet (too early after the last one, or its direction must
// turn first), the iteration waits in a one-item slot and o_ready falls, so the source (the feed
// governor's core) holds instead of losing or bunching steps. An iteration without steps, or one
// whose pulses can start at once, passes in the cycle it arrives: one iteration per clock.
//
// Protocol: the source presents i_valid with i_step/i_dir one cycle after it saw o_ready high
// (its registered outputs after an iteration it performed on o_ready); o_ready is combinational
// from the registers and the presented item. i_estop (level) stops every pulse at the next edge,
// drops the waiting item and holds o_ready low; the direction pins keep their value. A pulse cut
// by i_estop has had its active edge (it was counted on o_step_event): position counters that
// count o_step_event stay true. o_overrun is sticky: an item arrived while one was waiting (the
// source broke the protocol); that item is dropped.
//
// Parameters:
//   AXES         1 .. DECAS_MAX_AXES
//   TIMING_BITS  2 .. 16: width of each timing setting and of the cycle counters (saturating)
`default_nettype none
`include "decas_defs.vh"

module decas_step_stage #(
    parameter integer AXES        = 3,  // axes (1..6)
    parameter integer TIMING_BITS = 16  // bits of a timing setting (2..16)
) (
    input  wire                        i_clk,
    input  wire                        i_reset,          // synchronous: pins inactive, slot empty, counters "long ago"
    // Timing per axis a at [a*TIMING_BITS +: TIMING_BITS], in clock cycles; polarity per axis.
    input  wire [AXES*TIMING_BITS-1:0] i_step_len,
    input  wire [AXES*TIMING_BITS-1:0] i_step_space,
    input  wire [AXES*TIMING_BITS-1:0] i_dir_setup,
    input  wire [AXES*TIMING_BITS-1:0] i_dir_hold,
    input  wire [AXES-1:0]             i_step_invert,    // 1: the step pin is active low
    input  wire [AXES-1:0]             i_dir_invert,     // 1: the dir pin is high for the positive direction
    // One iteration's steps.
    input  wire                        i_valid,
    input  wire [AXES-1:0]             i_step,           // axis steps in this iteration
    input  wire [AXES-1:0]             i_dir,            // 1 = negative direction (as the core's o_dir)
    output wire                        o_ready,          // the next iteration may be performed
    input  wire                        i_estop,          // level: stop every pulse, drop the waiting item
    // Pins (registered state, polarity applied).
    output wire [AXES-1:0]             o_step_pin,
    output wire [AXES-1:0]             o_dir_pin,
    output wire [AXES-1:0]             o_step_event,     // first active cycle of a pulse (its active edge was the last clock edge)
    output wire [AXES-1:0]             o_step_negative,  // with o_step_event: the pulse is a negative step
    output reg                         o_overrun         // sticky: an item arrived while one waited (dropped)
);
    generate
        if (AXES < 1 || AXES > `DECAS_MAX_AXES) begin : g_bad_axes
            $error("decas_step_stage: AXES must be 1 .. DECAS_MAX_AXES");
            decas_illegal_parameter_step_stage_axes u_illegal ();
        end
        if (TIMING_BITS < 2 || TIMING_BITS > 16) begin : g_bad_timing_bits
            $error("decas_step_stage: TIMING_BITS must be 2 .. 16");
            decas_illegal_parameter_step_stage_timing_bits u_illegal ();
        end
    endgenerate

    localparam integer TB = TIMING_BITS;
    localparam [TB-1:0] AGE_MAX = {TB{1'b1}};
    localparam [TB-1:0] AGE_ONE = {{(TB-1){1'b0}}, 1'b1};

    // Per axis: the logical pins and how many cycles each has had its present value (1 in the
    // first cycle after a change, saturating: AGE_MAX means "long ago", as after reset).
    reg [AXES-1:0]    r_step;   // 1 = pulse active
    reg [AXES-1:0]    r_dir;    // 1 = negative
    reg [TB*AXES-1:0] r_step_age;
    reg [TB*AXES-1:0] r_dir_age;

    // The one-item slot.
    reg            r_wait;
    reg [AXES-1:0] r_wait_step;
    reg [AXES-1:0] r_wait_dir;

    // The item considered this cycle: the waiting one, else the presented one.
    wire            item_valid = r_wait | i_valid;
    wire [AXES-1:0] item_step  = r_wait ? r_wait_step : i_step;
    wire [AXES-1:0] item_dir   = r_wait ? r_wait_dir : i_dir;

    // The compares that decide a start or a turn are registered, from the ages after the edge
    // and the settings of the clock before it (they change only while nothing moves): with no
    // carry chain between the registers and o_ready, the governor's enable comes early.
    reg [AXES-1:0] r_space_ok;  // step age >= step space
    reg [AXES-1:0] r_setup_ok;  // dir age >= dir setup
    reg [AXES-1:0] r_hold_ok;   // step age >= dir hold

    wire [AXES-1:0] can_start;  // the axis's pulse may start at this edge
    wire [AXES-1:0] may_turn;   // the axis's dir pin may change at this edge
    wire [AXES-1:0] step_next, dir_next, space_ok_next, setup_ok_next, hold_ok_next;
    wire [TB*AXES-1:0] step_age_next, dir_age_next;
    wire fire;
    genvar a;
    generate
        for (a = 0; a < AXES; a = a + 1) begin : g_axis
            wire [TB-1:0] step_age = r_step_age[a*TB +: TB];
            wire [TB-1:0] dir_age  = r_dir_age[a*TB +: TB];
            assign can_start[a] = !r_step[a] && r_dir[a] == item_dir[a] && r_space_ok[a] && r_setup_ok[a];
            assign may_turn[a]  = !r_step[a] && r_dir[a] != item_dir[a] && r_hold_ok[a];
            // step pin: start on fire, end after STEP_LEN cycles or at once on e-stop
            wire pulse_end   = r_step[a] && (i_estop || step_age >= i_step_len[a*TB +: TB]);
            wire pulse_start = fire && item_step[a];
            // dir pin: turns for a waiting step in the other direction, once the hold is over
            wire turn = item_valid && !i_estop && item_step[a] && may_turn[a];
            assign step_next[a] = pulse_end ? 1'b0 : pulse_start ? 1'b1 : r_step[a];
            assign dir_next[a]  = turn ? item_dir[a] : r_dir[a];
            wire [TB-1:0] step_age_after = (pulse_end || pulse_start) ? AGE_ONE
                                         : step_age != AGE_MAX ? step_age + AGE_ONE : step_age;
            wire [TB-1:0] dir_age_after  = turn ? AGE_ONE : dir_age != AGE_MAX ? dir_age + AGE_ONE : dir_age;
            assign step_age_next[a*TB +: TB] = step_age_after;
            assign dir_age_next[a*TB +: TB]  = dir_age_after;
            assign space_ok_next[a] = step_age_after >= i_step_space[a*TB +: TB];
            assign setup_ok_next[a] = dir_age_after >= i_dir_setup[a*TB +: TB];
            assign hold_ok_next[a]  = step_age_after >= i_dir_hold[a*TB +: TB];
        end
    endgenerate

    // The item goes out when every axis that steps in it can start its pulse.
    assign fire = item_valid && !i_estop && ((item_step & ~can_start) == {AXES{1'b0}});
    // The source may perform its next iteration when the slot will be free at the next edge.
    assign o_ready = !i_reset && !i_estop && (!item_valid || fire);

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_step     <= {AXES{1'b0}};
            r_dir      <= {AXES{1'b0}};
            r_step_age <= {AXES{AGE_MAX}};
            r_dir_age  <= {AXES{AGE_MAX}};
            r_space_ok <= {AXES{1'b1}};   // AGE_MAX is at least every setting
            r_setup_ok <= {AXES{1'b1}};
            r_hold_ok  <= {AXES{1'b1}};
            r_wait     <= 1'b0;
            o_overrun  <= 1'b0;
        end else begin
            r_step     <= step_next;
            r_dir      <= dir_next;
            r_step_age <= step_age_next;
            r_dir_age  <= dir_age_next;
            r_space_ok <= space_ok_next;
            r_setup_ok <= setup_ok_next;
            r_hold_ok  <= hold_ok_next;
            // the slot
            if (i_estop || fire) begin
                r_wait <= 1'b0;
            end else if (i_valid && !r_wait) begin
                r_wait      <= 1'b1;
                r_wait_step <= i_step;
                r_wait_dir  <= i_dir;
            end
            if (i_valid && r_wait) o_overrun <= 1'b1;
        end
    end

    wire [AXES-1:0] first_cycle;
    generate
        for (a = 0; a < AXES; a = a + 1) begin : g_event
            assign first_cycle[a] = r_step[a] && r_step_age[a*TB +: TB] == AGE_ONE;
        end
    endgenerate
    assign o_step_pin      = r_step ^ i_step_invert;
    assign o_dir_pin       = r_dir ^ i_dir_invert;
    assign o_step_event    = first_cycle;
    assign o_step_negative = first_cycle & r_dir;

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job step_stage): the pin timing is never broken, a
    // pulse starts exactly for the steps of a fired item and in their direction, and the slot
    // never overflows while the source keeps the protocol. The checkers measure the logical pins
    // with their own counters, not the stage's.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);
    // The source presents an item only one cycle after o_ready; the host changes the timing
    // only while nothing moves (here: never).
    reg f_ready_before = 1'b0;  // o_ready in the previous cycle, not in reset
    reg f_estop_before = 1'b0;  // i_estop in the previous cycle
    reg f_fire_before  = 1'b0;  // the item fired at the last edge ...
    reg [AXES-1:0] f_fired_step, f_fired_dir;  // ... with these steps and directions
    reg f_live = 1'b0;          // out of reset for at least one cycle
    always @(posedge i_clk) begin
        f_ready_before <= o_ready && !i_reset;
        f_estop_before <= i_estop;
        f_fire_before  <= fire && !i_reset;
        f_fired_step   <= item_step;
        f_fired_dir    <= item_dir;
        f_live         <= f_past_valid && !i_reset;
    end
    always @(*) if (i_valid) assume(f_ready_before);
    reg [4*AXES*TB-1:0] f_timing;  // the timing as it was at the first cycle
    always @(posedge i_clk) if (!f_past_valid) f_timing <= {i_step_len, i_step_space, i_dir_setup, i_dir_hold};
    always @(*) if (f_past_valid) assume({i_step_len, i_step_space, i_dir_setup, i_dir_hold} == f_timing);

    // Per axis: the pins of the previous cycle and how long they had had their value then.
    localparam [TB:0] F_MAX = {(TB+1){1'b1}};
    reg [AXES-1:0] f_step_before, f_dir_before;
    reg [TB:0]     f_step_count [0:AXES-1];  // cycles the step pin had its value, up to the previous cycle
    reg [TB:0]     f_dir_count  [0:AXES-1];
    integer j;
    always @(posedge i_clk) begin
        f_step_before <= r_step;
        f_dir_before  <= r_dir;
        for (j = 0; j < AXES; j = j + 1) begin
            if (i_reset || !f_past_valid) begin
                f_step_count[j] <= F_MAX;
                f_dir_count[j]  <= F_MAX;
            end else begin
                // count including this cycle; restart when the pin changed at the last edge
                if (f_live && r_step[j] != f_step_before[j]) f_step_count[j] <= 1;
                else if (f_step_count[j] != F_MAX)           f_step_count[j] <= f_step_count[j] + 1'b1;
                if (f_live && r_dir[j] != f_dir_before[j])   f_dir_count[j]  <= 1;
                else if (f_dir_count[j] != F_MAX)            f_dir_count[j]  <= f_dir_count[j] + 1'b1;
            end
        end
    end
    generate
        for (a = 0; a < AXES; a = a + 1) begin : g_formal_axis
            wire [TB:0] len   = {1'b0, i_step_len[a*TB +: TB]};
            wire [TB:0] space = {1'b0, i_step_space[a*TB +: TB]};
            wire [TB:0] setup = {1'b0, i_dir_setup[a*TB +: TB]};
            wire [TB:0] hold  = {1'b0, i_dir_hold[a*TB +: TB]};
            wire rose  = f_live && r_step[a] && !f_step_before[a];   // the pulse started at the last edge
            wire fell  = f_live && !r_step[a] && f_step_before[a];
            wire turned = f_live && r_dir[a] != f_dir_before[a];
            // f_step_count / f_dir_count here: how long the pins had their value before that edge
            always @(*) if (f_past_valid) begin
                if (rose) begin
                    assert(f_step_count[a] >= space && f_step_count[a] >= 1);   // step space
                    assert(!turned && f_dir_count[a] >= setup);                 // dir setup (>= 1: no turn at the edge)
                end
                if (fell && !f_estop_before) assert(f_step_count[a] == (len == 0 ? 1 : len) || f_step_count[a] == F_MAX);
                if (turned) assert(!f_step_before[a] && !r_step[a] && f_step_count[a] >= hold);  // dir hold
                // a pulse starts exactly for a fired item's step, in its direction
                if (f_live) assert(rose == (f_fire_before && f_fired_step[a]));
                if (rose) assert(r_dir[a] == f_fired_dir[a]);
                // the registered compares stand for the compares (the timing is constant here)
                if (!i_reset) begin
                    assert(r_space_ok[a] == (r_step_age[a*TB +: TB] >= i_step_space[a*TB +: TB]));
                    assert(r_setup_ok[a] == (r_dir_age[a*TB +: TB] >= i_dir_setup[a*TB +: TB]));
                    assert(r_hold_ok[a] == (r_step_age[a*TB +: TB] >= i_dir_hold[a*TB +: TB]));
                end
            end
        end
    endgenerate
    always @(*) if (f_past_valid) begin
        assert(!o_overrun);                  // the protocol keeps the slot from overflowing
        if (i_estop) assert(!o_ready && !fire);
        if (f_live && f_estop_before) assert(r_step == {AXES{1'b0}} && !r_wait);  // e-stop: all pulses end at once
    end
    always @(*) if (f_past_valid && !i_reset) begin
        cover(f_live && r_wait && (r_wait_dir != r_dir) && (r_wait_step != {AXES{1'b0}}));  // a turn is waited for
        cover(f_live && r_step[0] && r_step_age[TB-1:0] == AGE_ONE && f_dir_count[0] == {1'b0, i_dir_setup[TB-1:0]}
              && i_dir_setup[TB-1:0] > AGE_ONE);                                       // a start right at the setup time
    end
`endif
endmodule
