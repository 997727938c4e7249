// decas_card -- the motion card: host link, command unit, segment queue, governed core, step/dir
// stage and position counters, with the card's run / feed-hold / e-stop state (docs/card.md,
// "Card top").
//
// Data path: SPI pins -> decas_spi_link -> decas_card_cmd -> decas_segment_queue (images to the
// core's load port, profiles to the governor's) -> decas_governed_core -> decas_step_stage ->
// step/dir pins; decas_position_counters count the stage's step events. The card keeps four
// state bits, every one a register:
//   latched  (reset value 1) the e-stop is latched: the governed core is held in reset, the
//            stage's i_estop is high (no pulse, o_ready low), the queue keeps what it holds,
//            the command unit answers NOT_NOW to everything but NOP, READ_STATUS, ABORT and
//            REARM. Set by the e-stop pin (synchronized), ABORT, and any fault (the core's,
//            the governor's, a stage overrun); cleared by REARM unless one of these is present.
//            The clock that sets it (latch_set) already stops the stage and flushes the queue.
//   started  set by START; cleared with every latch. The governor runs (i_enable) only while
//            started, not latched and the stage is ready (back-pressure of the step timing).
//   feed     set by HOLD, cleared by RESUME and with every latch: the governor's i_feed_hold
//   hold     (its feed ramps down to 0 at the profile's acceleration, and back up on RESUME).
//   underrun sticky: the core went idle while started (cleared by START and REARM).
// and a sticky fault bit (cleared by REARM). The timing settings may change (i_idle of the
// command unit) only while not started.
//
// Parameters:
//   DEGREE, AXES, M_MAX, FRAC_BITS  the governed core's (decas_core, exact mode)
//   QUEUE_DEPTH_LOG2  the segment queue's DEPTH_LOG2 (2 .. 14)
//   TIMING_BITS       bits of each step timing setting (2 .. 16)
//   MAX_PAYLOAD       the link's largest request payload (DECAS_CARD_CONFIG_BYTES .. 65535, so
//                     that WRITE_CONFIG and a PUSH of one entry fit)
//   STOP_AHEAD        1 (default): the governor slows down ahead of the queue's end, from the
//                     lengths of the whole segments queued (decas_ahead_length, docs/governor.md 3.3);
//                     0: it stops where the queue runs dry, at the speed it has there
// AXES must be 1 .. DECAS_MAX_AXES (the command unit's, stage's and counters' range).
`default_nettype none
`include "decas_defs.vh"

module decas_card #(
    parameter integer DEGREE           = 3,
    parameter integer AXES             = 3,
    parameter integer M_MAX            = 20,
    parameter integer FRAC_BITS        = 0,
    parameter integer QUEUE_DEPTH_LOG2 = 9,
    parameter integer TIMING_BITS      = 16,
    parameter integer MAX_PAYLOAD      = 255,
    parameter integer STOP_AHEAD       = 1
) (
    input  wire                   i_clk,
    input  wire                   i_reset,        // synchronous: everything, the e-stop latched
    // host link (SPI mode 0; asynchronous pins, synchronized inside the link)
    input  wire                   i_sclk,
    input  wire                   i_cs_n,
    input  wire                   i_mosi,
    output wire                   o_miso,
    // e-stop input (asynchronous, active high)
    input  wire                   i_estop,
    // drives
    output wire [AXES-1:0]        o_step_pin,
    output wire [AXES-1:0]        o_dir_pin,
    output wire                   o_enable,       // registered: the drives may be enabled (the e-stop is not latched)
    // status (also in READ_STATUS)
    output wire [7:0]             o_state,        // DECAS_CARD_STATE_* bits, registered
    output wire [AXES*32-1:0]     o_positions,    // axis a at [a*32 +: 32], signed
    output wire [QUEUE_DEPTH_LOG2:0] o_queue_level,
    output wire [15:0]            o_tag           // registered: the tag of the core's last iteration (the segment a waiting or passing step belongs to)
);
    generate
        if (MAX_PAYLOAD < `DECAS_CARD_CONFIG_BYTES || MAX_PAYLOAD > 65535) begin : g_bad_max_payload
            $error("decas_card: MAX_PAYLOAD must be DECAS_CARD_CONFIG_BYTES .. 65535 (WRITE_CONFIG must fit)");
            decas_illegal_parameter_card_MAX_PAYLOAD u_illegal ();
        end
    endgenerate

    localparam integer QW = QUEUE_DEPTH_LOG2 + 1;
    localparam integer TW = AXES * TIMING_BITS;
    localparam integer SW = `DECAS_GOV_NORM_FRAC_BITS + AXES + `DECAS_GOV_BUDGET_SHIFT;  // V
    localparam integer BW = SW + $clog2(1 + (AXES - 1) * `DECAS_GOV_CORDIC_STAGES + 2) + 1;  // B
    localparam integer NW = `DECAS_GOV_NORM_FRAC_BITS + AXES + 2;  // c
    localparam [7:0] ST_STARTED = `DECAS_CARD_STATE_STARTED;
    localparam [7:0] ST_FEED_HOLD = `DECAS_CARD_STATE_FEED_HOLD;
    localparam [7:0] ST_BUSY = `DECAS_CARD_STATE_BUSY;
    localparam [7:0] ST_HELD = `DECAS_CARD_STATE_HELD;
    localparam [7:0] ST_UNDERRUN = `DECAS_CARD_STATE_UNDERRUN;
    localparam [7:0] ST_ESTOP_LATCHED = `DECAS_CARD_STATE_ESTOP_LATCHED;
    localparam [7:0] ST_ESTOP_PIN = `DECAS_CARD_STATE_ESTOP_PIN;
    localparam [7:0] ST_FAULT = `DECAS_CARD_STATE_FAULT;

    // ---------------------------------------------------------------- state
    reg  r_latched, r_started, r_feed_hold, r_underrun, r_fault, r_was_busy;
    reg  [7:0] r_state;
    wire estop_pin;

    // ---------------------------------------------------------------- link and command unit
    wire        rx_header, rx_byte_valid, rx_good, rx_crc_error, rx_abort;
    wire [7:0]  rx_cmd, rx_byte;
    wire [7:0]  rx_seq;
    /* verilator lint_off UNUSEDSIGNAL */ // the byte index and the good-frame count are the link's own (not used by the card)
    wire [15:0] rx_index, frames_good;
    wire        link_busy;
    /* verilator lint_on UNUSEDSIGNAL */
    wire [15:0] rx_len, tx_index, crc_errors, frame_errors;
    wire [7:0]  tx_status, tx_byte;
    wire [15:0] tx_len;

    decas_spi_link #(.MAX_PAYLOAD(MAX_PAYLOAD)) u_link (
        .i_clk          (i_clk),
        .i_reset        (i_reset),
        .i_sclk         (i_sclk),
        .i_cs_n         (i_cs_n),
        .i_mosi         (i_mosi),
        .o_miso         (o_miso),
        .o_rx_header    (rx_header),
        .o_rx_cmd       (rx_cmd),
        .o_rx_seq       (rx_seq),
        .o_rx_len       (rx_len),
        .o_rx_byte_valid(rx_byte_valid),
        .o_rx_byte      (rx_byte),
        .o_rx_index     (rx_index),
        .o_rx_good      (rx_good),
        .o_rx_crc_error (rx_crc_error),
        .o_rx_abort     (rx_abort),
        .i_tx_status    (tx_status),
        .i_tx_len       (tx_len),
        .o_tx_index     (tx_index),
        .i_tx_byte      (tx_byte),
        .o_crc_errors   (crc_errors),
        .o_frame_errors (frame_errors),
        .o_frames_good  (frames_good),
        .o_busy         (link_busy)
    );

    wire [QW-1:0] queue_free, queue_level;
    wire          wr_valid, wr_port, wr_last, cmd_commit, cmd_discard;
    wire [31:0]   wr_word;
    /* verilator lint_off UNUSEDSIGNAL */ // counted in READ_STATUS by the unit itself
    wire [15:0]   refused_pushes;
    /* verilator lint_on UNUSEDSIGNAL */
    wire          cmd_start, cmd_hold, cmd_resume, cmd_abort, cmd_rearm;
    wire [TW-1:0] step_len, step_space, dir_setup, dir_hold;
    wire [AXES-1:0] step_invert, dir_invert;
    wire [7:0]    override_percent, override_full;
    wire [15:0]   override_ramp;
    wire [7:0]    override_effective;  // E (decas_feed_override), reported by READ_STATUS
    wire [15:0]   tag16;

    decas_card_cmd #(.AXES(AXES), .TIMING_BITS(TIMING_BITS), .QUEUE_DEPTH_LOG2(QUEUE_DEPTH_LOG2),
                     .DEGREE(DEGREE), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS), .MAX_PAYLOAD(MAX_PAYLOAD)) u_cmd (
        .i_clk           (i_clk),
        .i_reset         (i_reset),
        .i_rx_header     (rx_header),
        .i_rx_cmd        (rx_cmd),
        .i_rx_seq        (rx_seq),
        .i_rx_len        (rx_len),
        .i_rx_byte_valid (rx_byte_valid),
        .i_rx_byte       (rx_byte),
        .i_rx_good       (rx_good),
        .i_rx_crc_error  (rx_crc_error),
        .i_rx_abort      (rx_abort),
        .o_tx_status     (tx_status),
        .o_tx_len        (tx_len),
        .i_tx_index      (tx_index),
        .o_tx_byte       (tx_byte),
        .i_queue_free    (queue_free),
        .i_queue_level   (queue_level),
        .o_wr_valid      (wr_valid),
        .o_wr_word       (wr_word),
        .o_wr_port       (wr_port),
        .o_wr_last       (wr_last),
        .o_commit        (cmd_commit),
        .o_discard       (cmd_discard),
        .o_refused_pushes(refused_pushes),
        .o_start         (cmd_start),
        .o_hold          (cmd_hold),
        .o_resume        (cmd_resume),
        .o_abort         (cmd_abort),
        .o_rearm         (cmd_rearm),
        .i_idle          (~r_started),
        .i_estop_latched (r_latched),
        .o_step_len      (step_len),
        .o_step_space    (step_space),
        .o_dir_setup     (dir_setup),
        .o_dir_hold      (dir_hold),
        .o_step_invert   (step_invert),
        .o_dir_invert    (dir_invert),
        .o_override      (override_percent),
        .o_override_full (override_full),
        .o_override_ramp (override_ramp),
        .i_state         (r_state),
        .i_crc_errors    (crc_errors),
        .i_frame_errors  (frame_errors),
        .i_tag           (tag16),
        .i_override_effective (override_effective),
        .i_positions     (o_positions)
    );

    // ---------------------------------------------------------------- e-stop and faults
    decas_sync #(.RESET_VALUE(0)) u_estop_sync (
        .i_clk  (i_clk),
        .i_reset(i_reset),
        .i_d    (i_estop),
        .o_q    (estop_pin)
    );

    wire core_fault, gov_fault, stage_overrun;
    wire fault_now = core_fault | gov_fault | stage_overrun;
    // Latch in this clock: the stage stops at this edge, the queue is flushed at it.
    wire latch_set = estop_pin | cmd_abort | fault_now;
    wire stop      = latch_set | r_latched;  // the stage's e-stop, the core's hold

    // ---------------------------------------------------------------- segment queue
    wire          ld_valid, ld_ready, ld_last, gv_valid, gv_ready, gv_last;
    wire [31:0]   ld_data, gv_data;
    /* verilator lint_off UNUSEDSIGNAL */ // what the command unit already checks (free space) or the card does not report
    wire          wr_room, wr_overflow;
    wire [QW-1:0] queue_staged, queue_frames;
    /* verilator lint_on UNUSEDSIGNAL */

    decas_segment_queue #(.DEPTH_LOG2(QUEUE_DEPTH_LOG2)) u_queue (
        .i_clk        (i_clk),
        .i_reset      (i_reset),
        .i_wr_valid   (wr_valid),
        .i_wr_word    (wr_word),
        .i_wr_port    (wr_port),
        .i_wr_last    (wr_last),
        .i_commit     (cmd_commit),
        .i_discard    (cmd_discard),
        .i_flush      (latch_set),
        .o_wr_room    (wr_room),
        .o_wr_overflow(wr_overflow),
        .o_level      (queue_level),
        .o_free       (queue_free),
        .o_staged     (queue_staged),
        .o_frames     (queue_frames),
        .o_ld_valid   (ld_valid),
        .i_ld_ready   (ld_ready),
        .o_ld_data    (ld_data),
        .o_ld_last    (ld_last),
        .o_gv_valid   (gv_valid),
        .i_gv_ready   (gv_ready),
        .o_gv_data    (gv_data),
        .o_gv_last    (gv_last)
    );

    // ---------------------------------------------------------------- lengths queued ahead
    wire [M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_STOP_AHEAD_LOG2:0] ahead;
    decas_ahead_length #(.AXES(AXES), .M_MAX(M_MAX)) u_ahead (
        .i_clk      (i_clk),
        .i_reset    (i_reset),
        .i_flush    (latch_set),
        .i_wr_valid (wr_valid),
        .i_wr_port  (wr_port),
        .i_wr_word  (wr_word),
        .i_wr_last  (wr_last),
        .i_commit   (cmd_commit),
        .i_discard  (cmd_discard),
        .o_ahead    (ahead)
    );

    // ---------------------------------------------------------------- governed core
    wire            core_reset = i_reset | r_latched;
    wire            stage_ready;
    wire            core_tick, core_busy;
    wire [AXES-1:0] core_step, core_dir;
    wire [`DECAS_HDR_TAG_BITS-1:0] core_tag;
    /* verilator lint_off UNUSEDSIGNAL */ // status the card folds into its fault bit or does not report
    wire            core_seg_last, core_pending, core_ce, core_activate, gv_pending;
    wire [`DECAS_FAULT_CODE_BITS-1:0] core_fault_code, gv_fault_code;
    wire [`DECAS_LD_ERROR_COUNT_BITS-1:0] core_ld_errors, gv_ld_errors;
    wire [BW-1:0]   gov_budget;
    wire [NW-1:0]   gov_norm;
    /* verilator lint_on UNUSEDSIGNAL */
    wire [SW-1:0]   gov_feed;
    wire            gov_at_target;

    // ---------------------------------------------------------------- feed override
    // (docs/card.md, "Feed override") time dilation of the governor's enable by a DDA
    wire       standing = gov_feed == {SW{1'b0}};
    wire       may_run  = r_started & ~stop & stage_ready;  // the governor could run in this clock
    wire       override_tick;
    decas_feed_override u_override (
        .i_clk       (i_clk),
        .i_reset     (i_reset),
        .i_clear     (core_reset | ~r_started),
        .i_run       (may_run),
        .i_standing  (standing),
        .i_at_target (gov_at_target),
        .i_override  (override_percent),
        .i_full      (override_full),
        .i_ramp      (override_ramp),
        .o_tick      (override_tick),
        .o_effective (override_effective)
    );

    decas_governed_core #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS),
                          .STOP_AHEAD(STOP_AHEAD)) u_core (
        .i_clk          (i_clk),
        .i_reset        (core_reset),
        .i_enable       (override_tick),
        .i_feed_hold    (r_feed_hold),
        .i_ld_valid     (ld_valid),
        .o_ld_ready     (ld_ready),
        .i_ld_data      (ld_data),
        .i_ld_last      (ld_last),
        .i_gv_valid     (gv_valid),
        .o_gv_ready     (gv_ready),
        .i_gv_data      (gv_data),
        .i_gv_last      (gv_last),
        .i_ahead        (ahead),
        .o_tick         (core_tick),
        .o_step         (core_step),
        .o_dir          (core_dir),
        .o_tag          (core_tag),
        .o_seg_last     (core_seg_last),
        .o_busy         (core_busy),
        .o_pending      (core_pending),
        .o_fault        (core_fault),
        .o_fault_code   (core_fault_code),
        .o_ld_errors    (core_ld_errors),
        .o_ce           (core_ce),
        .o_activate     (core_activate),
        .o_gv_pending   (gv_pending),
        .o_gv_fault     (gov_fault),
        .o_gv_fault_code(gv_fault_code),
        .o_gv_ld_errors (gv_ld_errors),
        .o_feed         (gov_feed),
        .o_at_target    (gov_at_target),
        .o_budget       (gov_budget),
        .o_norm         (gov_norm)
    );
    assign tag16 = {{(16 - `DECAS_HDR_TAG_BITS){1'b0}}, core_tag};

    // ---------------------------------------------------------------- step/dir stage, counters
    wire [AXES-1:0] step_event, step_negative;

    decas_step_stage #(.AXES(AXES), .TIMING_BITS(TIMING_BITS)) u_stage (
        .i_clk          (i_clk),
        .i_reset        (i_reset),
        .i_step_len     (step_len),
        .i_step_space   (step_space),
        .i_dir_setup    (dir_setup),
        .i_dir_hold     (dir_hold),
        .i_step_invert  (step_invert),
        .i_dir_invert   (dir_invert),
        .i_valid        (core_tick),
        .i_step         (core_step),
        .i_dir          (core_dir),
        .o_ready        (stage_ready),
        .i_estop        (stop),
        .o_step_pin     (o_step_pin),
        .o_dir_pin      (o_dir_pin),
        .o_step_event   (step_event),
        .o_step_negative(step_negative),
        .o_overrun      (stage_overrun)
    );

    decas_position_counters #(.AXES(AXES), .POSITION_BITS(32)) u_counters (
        .i_clk          (i_clk),
        .i_reset        (i_reset),
        .i_step_event   (step_event),
        .i_step_negative(step_negative),
        .i_load         ({AXES{1'b0}}),
        .i_load_value   ({AXES*32{1'b0}}),
        .o_position     (o_positions)
    );

    // ---------------------------------------------------------------- the card's state
    wire held = r_feed_hold & standing;
    always @(posedge i_clk) begin
        if (i_reset) begin
            r_latched   <= 1'b1;
            r_started   <= 1'b0;
            r_feed_hold <= 1'b0;
            r_underrun  <= 1'b0;
            r_fault     <= 1'b0;
            r_was_busy  <= 1'b0;
            r_state     <= 8'd0;
        end else begin
            if (latch_set)      r_latched <= 1'b1;
            else if (cmd_rearm) r_latched <= 1'b0;
            if (latch_set)      r_started <= 1'b0;
            else if (cmd_start) r_started <= 1'b1;
            if (latch_set)       r_feed_hold <= 1'b0;
            else if (cmd_hold)   r_feed_hold <= 1'b1;
            else if (cmd_resume) r_feed_hold <= 1'b0;
            if (cmd_start | (cmd_rearm & ~latch_set)) r_underrun <= 1'b0;
            else if (r_started & r_was_busy & ~core_busy) r_underrun <= 1'b1;
            if (fault_now)                   r_fault <= 1'b1;
            else if (cmd_rearm & ~latch_set) r_fault <= 1'b0;
            r_was_busy <= core_busy;
            r_state    <= (r_started   ? ST_STARTED : 8'd0)
                        | (r_feed_hold ? ST_FEED_HOLD : 8'd0)
                        | (core_busy   ? ST_BUSY : 8'd0)
                        | (held        ? ST_HELD : 8'd0)
                        | (r_underrun  ? ST_UNDERRUN : 8'd0)
                        | (r_latched   ? ST_ESTOP_LATCHED : 8'd0)
                        | (estop_pin   ? ST_ESTOP_PIN : 8'd0)
                        | (r_fault     ? ST_FAULT : 8'd0);
        end
    end

    assign o_enable      = ~r_latched;
    assign o_state       = r_state;
    assign o_queue_level = queue_level;
    assign o_tag         = tag16;
endmodule

`default_nettype wire
