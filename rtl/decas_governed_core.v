// decas_governed_core -- the exact-mode decas_core under the feed governor (docs/governor.md,
// docs/rtl.md).
//
// decas_core (MODE = DECAS_MODE_EXACT) whose i_ce is the governor's o_ce: the core iterates at
// an edge exactly when the governor fires (o_ce high in that clock). The governor samples the
// core's D_1 registers and one-hot m every clock, takes a segment profile from its own load
// port at each image activation (o_activate of the core, the same edge), and holds while the
// core has faulted. Two load ports: the core's image (i_ld_*) and the governor's profile
// (i_gv_*), each double buffered with the framing of docs/rtl.md; the host sends a segment's
// profile before or while it sends the segment's image.
//
// Timing: o_ce is combinational from registers (the governor's); an iteration fired in clock t
// shows as o_tick in clock t+1 (as with decas_core's i_ce). An activation edge of a busy core
// is an iteration edge (a fire) too; an idle core activates a pending image at the next edge
// whatever o_ce, and the governor then warms up for P = 1 + (AXES-1)*DECAS_GOV_CORDIC_STAGES
// clocks before its first fire.
//
// DATAPATH = DECAS_DATAPATH_SERIAL puts decas_serial_core (with its D_1 copy, D1_PORT = 1) in
// place of decas_core: the governor then fires only while the core's o_iter_ready is high, the
// iteration's o_tick comes CLOCKS_PER_ITERATION - 1 edges after its fire, and the core
// activates the next image at the end of its last iteration (docs/governor.md 3.2).
//
// STOP_AHEAD = 1 gives the governor its stop ahead of an underrun (docs/governor.md 3.3): i_ahead
// is then the sum of the lengths L of the segments queued ahead of the profile port (the card's
// queue); with 0 it is unused.
//
// Parameters: DEGREE, AXES, M_MAX, FRAC_BITS as decas_core; the governor's norm normalizes D_1
// at the binary point s = DEGREE*m + FRAC_BITS. MODE must be DECAS_MODE_EXACT (the default, the
// only mode with D_1 registers): the governor takes neither paper nor rational segments, and a
// MODE of another value stops elaboration.
`default_nettype none
`include "decas_defs.vh"

module decas_governed_core #(
    parameter integer DEGREE = 3,   // see decas_core
    parameter integer AXES   = 3,   // see decas_core
    parameter integer M_MAX  = 20,  // see decas_core
    parameter integer FRAC_BITS = 0, // see decas_core
    parameter integer MODE   = `DECAS_MODE_EXACT, // must be DECAS_MODE_EXACT (see above)
    parameter integer DATAPATH = `DECAS_DATAPATH_PARALLEL,  // DECAS_DATAPATH_PARALLEL (decas_core) or _SERIAL
    parameter integer STOP_AHEAD = 0  // see decas_governor
) (
    input  wire              i_clk,
    input  wire              i_reset,      // synchronous, active high: core and governor
    input  wire              i_enable,     // iteration enable: low holds the governor (no fire, nothing moves)
    input  wire              i_feed_hold,  // feed hold: the governor ramps V down to 0 (docs/governor.md 3)
    // segment images (decas_core's load port)
    input  wire              i_ld_valid,
    output wire              o_ld_ready,
    input  wire [`DECAS_LOAD_WORD_BITS-1:0] i_ld_data,
    input  wire              i_ld_last,
    // segment profiles (the governor's load port, docs/governor.md 4)
    input  wire              i_gv_valid,
    output wire              o_gv_ready,
    input  wire [`DECAS_LOAD_WORD_BITS-1:0] i_gv_data,
    input  wire              i_gv_last,
    // STOP_AHEAD: the lengths of the segments queued ahead (docs/governor.md 3.3)
    input  wire [M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_STOP_AHEAD_LOG2:0] i_ahead,
    // the core's outputs (docs/rtl.md)
    output wire              o_tick,
    output wire [AXES-1:0]   o_step,
    output wire [AXES-1:0]   o_dir,
    output wire [`DECAS_HDR_TAG_BITS-1:0] o_tag,
    output wire              o_seg_last,
    output wire              o_busy,
    output wire              o_pending,
    output wire              o_fault,
    output wire [`DECAS_FAULT_CODE_BITS-1:0] o_fault_code,
    output wire [`DECAS_LD_ERROR_COUNT_BITS-1:0] o_ld_errors,
    // the governor's status
    output wire              o_ce,         // the core's i_ce: the governor fires in this clock
    output wire              o_activate,   // the core activates an image at this edge
    output wire              o_gv_pending, // a complete profile waits
    output wire              o_gv_fault,   // sticky: an activation found no profile pending
    output wire [`DECAS_FAULT_CODE_BITS-1:0] o_gv_fault_code,  // DECAS_GOV_FAULT_*
    output wire [`DECAS_LD_ERROR_COUNT_BITS-1:0] o_gv_ld_errors, // rejected profile frames
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_BUDGET_SHIFT-1:0] o_feed,   // V
    output wire              o_at_target,  // V equals the governor's target T (no ramp at this edge)
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_BUDGET_SHIFT
                 + $clog2(1 + (AXES-1)*`DECAS_GOV_CORDIC_STAGES + 2):0] o_budget,        // B (signed)
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+1:0] o_norm     // c
);
    generate
        if (MODE != `DECAS_MODE_EXACT) begin : g_bad_mode
            $error("decas_governed_core: MODE must be DECAS_MODE_EXACT (the feed governor takes neither paper nor rational cores)");
            decas_illegal_parameter_governed_MODE u_illegal ();
        end
        if (DATAPATH != `DECAS_DATAPATH_PARALLEL && DATAPATH != `DECAS_DATAPATH_SERIAL) begin : g_bad_datapath
            $error("decas_governed_core: DATAPATH must be DECAS_DATAPATH_PARALLEL or DECAS_DATAPATH_SERIAL");
            decas_illegal_parameter_governed_DATAPATH u_illegal ();
        end
    endgenerate

    wire                            activate;
    wire [AXES*(DEGREE*M_MAX+FRAC_BITS+2)-1:0] d1;
    wire [M_MAX:0]                  m_onehot;
    wire                            ce;
    wire                            iter_ready;

    generate
        if (DATAPATH == `DECAS_DATAPATH_SERIAL) begin : g_serial
            decas_serial_core #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS), .D1_PORT(1)) u_core (
                .i_clk       (i_clk),
                .i_reset     (i_reset),
                .i_ld_valid  (i_ld_valid),
                .o_ld_ready  (o_ld_ready),
                .i_ld_data   (i_ld_data),
                .i_ld_last   (i_ld_last),
                .i_ce        (ce),
                .o_iter_ready(iter_ready),
                .o_tick      (o_tick),
                .o_step      (o_step),
                .o_dir       (o_dir),
                .o_tag       (o_tag),
                .o_seg_last  (o_seg_last),
                .o_busy      (o_busy),
                .o_pending   (o_pending),
                .o_fault     (o_fault),
                .o_fault_code(o_fault_code),
                .o_ld_errors (o_ld_errors),
                .o_activate  (activate),
                .o_d1        (d1),
                .o_m_onehot  (m_onehot)
            );
        end else begin : g_parallel
            // The combinational velocity check: the governed core's Fmax is set by the governor
            // (docs/synthesis.md), and the registered one's chains would cost it its fit.
            decas_core #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .MODE(`DECAS_MODE_EXACT), .FRAC_BITS(FRAC_BITS),
                         .FAST_VEL_CHECK(0)) u_core (
                .i_clk       (i_clk),
                .i_reset     (i_reset),
                .i_ld_valid  (i_ld_valid),
                .o_ld_ready  (o_ld_ready),
                .i_ld_data   (i_ld_data),
                .i_ld_last   (i_ld_last),
                .i_ce        (ce),
                .o_tick      (o_tick),
                .o_step      (o_step),
                .o_dir       (o_dir),
                .o_tag       (o_tag),
                .o_seg_last  (o_seg_last),
                .o_busy      (o_busy),
                .o_pending   (o_pending),
                .o_fault     (o_fault),
                .o_fault_code(o_fault_code),
                .o_ld_errors (o_ld_errors),
                .o_activate  (activate),
                .o_d1        (d1),
                .o_m_onehot  (m_onehot)
            );
            assign iter_ready = 1'b1;  // decas_core iterates at any edge with i_ce
        end
    endgenerate

    decas_governor #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS),
                     .STOP_AHEAD(STOP_AHEAD)) u_governor (
        .i_clk       (i_clk),
        .i_reset     (i_reset),
        .i_enable    (i_enable),
        .i_feed_hold (i_feed_hold),
        .i_gv_valid  (i_gv_valid),
        .o_gv_ready  (o_gv_ready),
        .i_gv_data   (i_gv_data),
        .i_gv_last   (i_gv_last),
        .o_gv_pending(o_gv_pending),
        .i_busy      (o_busy),
        .i_activate  (activate),
        .i_core_fault(o_fault),
        .i_iter_ready(iter_ready),
        .i_d1        (d1),
        .i_m_onehot  (m_onehot),
        .i_ahead     (i_ahead),
        .o_ce        (ce),
        .o_fault     (o_gv_fault),
        .o_fault_code(o_gv_fault_code),
        .o_feed      (o_feed),
        .o_at_target (o_at_target),
        .o_budget    (o_budget),
        .o_norm      (o_norm),
        .o_ld_errors (o_gv_ld_errors)
    );
    assign o_ce       = ce;
    assign o_activate = activate;
endmodule

`default_nettype wire
