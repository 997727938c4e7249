// decas_feed_override -- the card's feed override, by time dilation (docs/card.md, "Feed
// override").
//
// A DDA enables the governor on E of every FULL clocks it could run: o_tick = i_run and
// dda + E >= FULL (not while i_clear). A low enable freezes the governor, so the planned motion runs at E / FULL of
// its speed on the same lattice path, every acceleration times (E / FULL)^2. E (o_effective)
// goes to G = min(i_override, i_full): at once while the feed is 0 (i_standing), one percent per
// i_ramp clocks while the governor cruises (i_at_target), not at all while it ramps, so that
// the override's steps and the profile's ramp never change the speed at one edge.
//
// The percentages are 8 bits and RAMP 16, the widths of the card's registers (docs/card.md,
// register map). FULL and RAMP may change only while i_clear and i_standing hold (the card
// writes them only while not started); the formal properties below assume it. The DDA's
// compare is dda >= FULL - E, with FULL - E in a register, to keep one carry chain between the
// registers and o_tick (the governor's enable: the card's longest path runs through it).
`default_nettype none
`include "decas_defs.vh"

module decas_feed_override (
    input  wire        i_clk,
    input  wire        i_reset,      // synchronous: E to the reset override, DDA and ramp count 0
    input  wire        i_clear,      // the DDA to 0, no tick (the core is reset or the card not started)
    input  wire        i_run,        // the governor could run in this clock (the DDA's enable)
    input  wire        i_standing,   // the governor's feed V is 0
    input  wire        i_at_target,  // the governor's feed is at its target (V = T)
    input  wire [7:0]  i_override,   // OVERRIDE, percent (1 .. 200)
    input  wire [7:0]  i_full,       // FULL, percent (100 .. 200)
    input  wire [15:0] i_ramp,       // RAMP, clocks per percent step of E (1 .. 65535)
    output wire        o_tick,       // enable the governor in this clock
    output wire [7:0]  o_effective   // E, percent
);
    localparam [7:0] OVERRIDE_RESET = `DECAS_CARD_OVERRIDE_RESET;

    wire [7:0]  goal = i_override < i_full ? i_override : i_full;  // G
    reg  [7:0]  r_effective;   // E
    reg  [15:0] r_ramp_count;  // cruising clocks towards E's next step
    reg  [7:0]  r_dda;         // < FULL while not cleared
    reg  [7:0]  r_gap;         // FULL - E (while not cleared: FULL changes only while cleared)

    // E and the ramp count after the edge
    wire [16:0] ramp_next = {1'b0, r_ramp_count} + 17'd1;
    wire        ramp_step = i_at_target && r_effective != goal && ramp_next >= {1'b0, i_ramp};
    wire [7:0]  effective_next = i_reset    ? OVERRIDE_RESET
                               : i_standing ? goal
                               : ramp_step  ? (r_effective < goal ? r_effective + 8'd1 : r_effective - 8'd1)
                               :              r_effective;
    wire        counting = !i_reset && !i_standing && i_at_target && r_effective != goal && !ramp_step;
    always @(posedge i_clk) begin
        r_effective  <= effective_next;
        r_ramp_count <= counting ? ramp_next[15:0] : 16'd0;
        r_gap        <= i_full - effective_next;
    end

    // dda + E >= FULL  <=>  dda >= FULL - E: one compare of registers (E <= FULL while not
    // cleared); after a tick dda + E - FULL = dda - (FULL - E), below FULL again.
    wire dda_carry = r_dda >= r_gap;
    always @(posedge i_clk) begin
        if (i_reset || i_clear) r_dda <= 8'd0;
        else if (i_run)         r_dda <= dda_carry ? r_dda - r_gap : r_dda + r_effective;
    end

    assign o_tick      = i_run & ~i_clear & dda_carry;
    assign o_effective = r_effective;

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job feed_override): E stays within its range and below
    // FULL, the DDA below FULL, the ticks are exactly floor(sum of E over the running clocks /
    // FULL) since the DDA was cleared, and E moves only as documented (at once while standing,
    // else by one percent after RAMP cruising clocks).
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);
    // the command unit keeps the registers in their ranges ...
    always @(*) assume(i_override >= `DECAS_CARD_OVERRIDE_MIN && i_override <= `DECAS_CARD_OVERRIDE_MAX);
    always @(*) assume(i_full >= `DECAS_CARD_OVERRIDE_FULL_MIN && i_full <= `DECAS_CARD_OVERRIDE_FULL_MAX);
    always @(*) assume(i_ramp >= `DECAS_CARD_OVERRIDE_RAMP_MIN);
    // ... and changes FULL and RAMP only while the card is not started (cleared, standing)
    // (with the last clock's values in registers: a clocked assume would act a clock late)
    reg [7:0]  f_full_before;
    reg [15:0] f_ramp_before;
    always @(posedge i_clk) begin
        f_full_before <= i_full;
        f_ramp_before <= i_ramp;
    end
    always @(*) if (f_past_valid && (i_full != f_full_before || i_ramp != f_ramp_before))
        assume(i_clear && i_standing);

    // The account since the DDA was last cleared: the sum of E over the running clocks and FULL
    // once per tick, both mod 2^16. sum = (FULL per tick) + dda with dda < FULL, and FULL is
    // constant while not cleared: the ticks are floor(sum / FULL).
    reg [15:0] f_sum = 16'd0, f_ticked = 16'd0;
    always @(posedge i_clk) begin
        if (i_reset || i_clear) begin
            f_sum <= 16'd0; f_ticked <= 16'd0;
        end else if (i_run) begin
            f_sum    <= f_sum + {8'd0, r_effective};
            f_ticked <= f_ticked + (o_tick ? {8'd0, i_full} : 16'd0);
        end
    end

    always @(*) if (f_past_valid && !i_reset) begin
        assert(r_effective >= `DECAS_CARD_OVERRIDE_MIN && r_effective <= `DECAS_CARD_OVERRIDE_MAX);
        if (!i_clear) begin
            assert(r_dda < i_full);
            assert(f_sum == f_ticked + {8'd0, r_dda});
        end
        if (o_tick) assert(i_run);
        if (!i_clear) assert(r_gap == i_full - r_effective);
    end
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        // E below FULL, the ramp count below RAMP, once they have held for a clock (they change
        // only while standing)
        if ($stable(i_full)) assert(r_effective <= i_full);
        if ($stable(i_ramp)) assert(r_ramp_count < i_ramp);
        // the count starts over or goes up by one
        assert(r_ramp_count == 16'd0 || r_ramp_count == $past(r_ramp_count) + 16'd1);
        if ($past(i_standing)) begin
            assert(r_effective == $past(goal));
        end else if (r_effective != $past(r_effective)) begin
            // one percent towards G, while cruising, after RAMP cruising clocks
            assert($past(i_at_target));
            assert($past(r_effective) != $past(goal));
            assert(r_effective == ($past(r_effective) < $past(goal) ? $past(r_effective) + 8'd1
                                                                     : $past(r_effective) - 8'd1));
            assert($past(r_ramp_count) == $past(i_ramp) - 16'd1);
        end
        if (r_ramp_count != 16'd0) assert($past(i_at_target) && !$past(i_standing));
        if (!$past(i_run)) assert(r_dda == $past(r_dda) || $past(i_clear));
    end

    always @(posedge i_clk) if (f_past_valid && !i_reset) begin
        cover(o_tick && r_effective == 8'd50 && i_full == 8'd100);
        cover(!i_standing && r_effective != $past(r_effective) && i_ramp == 16'd3);
        cover(!i_clear && f_ticked == {7'd0, i_full, 1'b0} && r_effective < i_full);
    end
`endif
endmodule

`default_nettype wire
