// decas_position_counters -- the motion card's position counters (docs/card.md, "Position
// counters").
//
// One signed counter per axis that counts the step pulses of decas_step_stage as they reach
// the pins: +1 for an o_step_event, -1 when o_step_negative is set with it. The host sets a
// position with i_load (while nothing moves; a load wins over an event in the same clock, which
// is then not counted). The counters wrap at 2^POSITION_BITS (two's complement: counting up
// from 2^(POSITION_BITS-1) - 1 gives -2^(POSITION_BITS-1)).
//
// Parameters:
//   AXES           1 .. DECAS_MAX_AXES
//   POSITION_BITS  8 .. 32: width of each counter
`default_nettype none
`include "decas_defs.vh"

module decas_position_counters #(
    parameter integer AXES          = 3,   // axes (1..6)
    parameter integer POSITION_BITS = 32   // bits of a counter (8..32)
) (
    input  wire                          i_clk,
    input  wire                          i_reset,          // synchronous: every position 0
    input  wire [AXES-1:0]               i_step_event,     // decas_step_stage o_step_event
    input  wire [AXES-1:0]               i_step_negative,  // decas_step_stage o_step_negative
    input  wire [AXES-1:0]               i_load,           // set axis a's position to its i_load_value
    input  wire [AXES*POSITION_BITS-1:0] i_load_value,     // axis a at [a*POSITION_BITS +: POSITION_BITS]
    output wire [AXES*POSITION_BITS-1:0] o_position        // axis a at [a*POSITION_BITS +: POSITION_BITS], signed
);
    generate
        if (AXES < 1 || AXES > `DECAS_MAX_AXES) begin : g_bad_axes
            $error("decas_position_counters: AXES must be 1 .. DECAS_MAX_AXES");
            decas_illegal_parameter_position_counters_axes u_illegal ();
        end
        if (POSITION_BITS < 8 || POSITION_BITS > 32) begin : g_bad_position_bits
            $error("decas_position_counters: POSITION_BITS must be 8 .. 32");
            decas_illegal_parameter_position_counters_position_bits u_illegal ();
        end
    endgenerate

    localparam integer PB = POSITION_BITS;
    localparam [PB-1:0] ONE = {{(PB-1){1'b0}}, 1'b1};

    reg [AXES*PB-1:0] r_position;
    integer k;
    always @(posedge i_clk) begin
        for (k = 0; k < AXES; k = k + 1) begin
            if (i_reset)              r_position[k*PB +: PB] <= {PB{1'b0}};
            else if (i_load[k])       r_position[k*PB +: PB] <= i_load_value[k*PB +: PB];
            else if (i_step_event[k]) r_position[k*PB +: PB] <= i_step_negative[k] ? r_position[k*PB +: PB] - ONE
                                                                                   : r_position[k*PB +: PB] + ONE;
        end
    end
    assign o_position = r_position;

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job position_counters): each counter equals the value
    // it was last set to (reset: 0, or a load) plus the positive minus the negative events
    // since then, modulo 2^POSITION_BITS, counted by separate counters of the checker.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);
    reg [PB-1:0] f_start [0:AXES-1];
    reg [PB-1:0] f_up    [0:AXES-1];
    reg [PB-1:0] f_down  [0:AXES-1];
    integer j;
    always @(posedge i_clk) begin
        for (j = 0; j < AXES; j = j + 1) begin
            if (i_reset || i_load[j]) begin
                f_start[j] <= i_reset ? {PB{1'b0}} : i_load_value[j*PB +: PB];
                f_up[j]    <= {PB{1'b0}};
                f_down[j]  <= {PB{1'b0}};
            end else if (i_step_event[j]) begin
                if (i_step_negative[j]) f_down[j] <= f_down[j] + 1'b1;
                else                    f_up[j]   <= f_up[j] + 1'b1;
            end
        end
    end
    genvar a;
    generate
        for (a = 0; a < AXES; a = a + 1) begin : g_formal_axis
            always @(*) if (f_past_valid) assert(o_position[a*PB +: PB] == f_start[a] + f_up[a] - f_down[a]);
            always @(*) if (f_past_valid && !i_reset) begin
                cover(o_position[a*PB +: PB] == {1'b1, {(PB-1){1'b0}}} && f_up[a] != {PB{1'b0}});  // wrapped upwards
                cover(f_down[a] == 3 && f_up[a] == 1);
            end
        end
    endgenerate
`endif
endmodule
