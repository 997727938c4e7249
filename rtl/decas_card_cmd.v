// decas_card_cmd -- the motion card's command unit (docs/card.md, "Command unit").
//
// Sits between the host link (decas_spi_link: its o_rx_* outputs, i_tx_* inputs and
// o_tx_index) and the rest of the card. It reads each request as the link delivers it and
// decides what it does only at the link's outcome pulses, so a frame with a CRC error or one
// cut short changes nothing:
//   PUSH          entries of 5 bytes (flags: bit 0 port, bit 1 last, others 0; then the word,
//                 big-endian), written staged into the segment queue as they arrive; committed
//                 on o_rx_good, discarded on any other outcome. Refused at the header (nothing
//                 staged) when the entries exceed i_queue_free: QUEUE_FULL, counted.
//   WRITE_CONFIG  address byte + 32-bit value: the step/dir stage's settings per axis (only
//                 while i_idle), the feed override (1..200 %, any time) and the override's
//                 FULL and RAMP (only while i_idle), written on o_rx_good.
//   OVERRIDE      one byte: the feed override, as WRITE_CONFIG to its register.
//   START, HOLD, RESUME, ABORT, REARM   a one-clock pulse each on o_rx_good.
//   READ_STATUS   a snapshot of the card's state at o_rx_good, read out through o_tx_byte.
//   READ_INFO     what the card was built as (DECAS_CARD_INFO_*), through the same register.
//   NOP           OK.
// A repeat (PUSH, START, HOLD, RESUME, OVERRIDE, ABORT or REARM with the SEQ, CMD and LEN of the
// last request answered after a good CRC) is not run again: it gets that request's status (the
// host resends a request whose reply it could not read; docs/card.md, "Repeats").
// While i_estop_latched every command but READ_STATUS, READ_INFO, NOP, ABORT and REARM is NOT_NOW. The
// reply status and length are registered in the clock after o_rx_good (the link's deadline is
// 8 SCLK periods later). Every output is a register.
//
// Parameters:
//   AXES              1 .. DECAS_MAX_AXES: axes of the step/dir stage and positions reported
//   TIMING_BITS       2 .. 16: bits of each step/dir timing setting (as decas_step_stage)
//   QUEUE_DEPTH_LOG2  2 .. 14: the segment queue's DEPTH_LOG2 (sizes i_queue_free, i_queue_level)
//   DEGREE, M_MAX, FRAC_BITS  0 .. 255, MAX_PAYLOAD 0 .. 65535: the card's core and link, only
//                     reported by READ_INFO (the card top checks their ranges)
`default_nettype none
`include "decas_defs.vh"

module decas_card_cmd #(
    parameter integer AXES             = 3,  // axes (1..DECAS_MAX_AXES)
    parameter integer TIMING_BITS      = 16, // bits of a timing setting (2..16)
    parameter integer QUEUE_DEPTH_LOG2 = 9,  // the segment queue's DEPTH_LOG2 (2..14)
    parameter integer DEGREE           = 3,  // READ_INFO only: the core's DEGREE
    parameter integer M_MAX            = 20, // READ_INFO only: the core's M_MAX
    parameter integer FRAC_BITS        = 0,  // READ_INFO only: the core's FRAC_BITS
    parameter integer MAX_PAYLOAD      = 255 // READ_INFO only: the link's MAX_PAYLOAD
) (
    input  wire                        i_clk,
    input  wire                        i_reset,          // synchronous: settings to their reset values, counter 0
    // From the link (decas_spi_link o_rx_*)
    input  wire                        i_rx_header,
    input  wire [7:0]                  i_rx_cmd,         // held from i_rx_header to the next header
    input  wire [7:0]                  i_rx_seq,         // likewise
    input  wire [15:0]                 i_rx_len,         // likewise
    input  wire                        i_rx_byte_valid,
    input  wire [7:0]                  i_rx_byte,
    input  wire                        i_rx_good,
    input  wire                        i_rx_crc_error,
    input  wire                        i_rx_abort,
    // To the link's reply port
    output reg  [7:0]                  o_tx_status,
    output reg  [15:0]                 o_tx_len,
    input  wire [15:0]                 i_tx_index,       // decas_spi_link o_tx_index
    output reg  [7:0]                  o_tx_byte,        // the snapshot byte at i_tx_index of the last clock
    // To the segment queue's write side (decas_segment_queue i_wr_*, i_commit, i_discard)
    input  wire [QUEUE_DEPTH_LOG2:0]   i_queue_free,
    input  wire [QUEUE_DEPTH_LOG2:0]   i_queue_level,
    output reg                         o_wr_valid,
    output reg  [31:0]                 o_wr_word,
    output reg                         o_wr_port,
    output reg                         o_wr_last,
    output reg                         o_commit,
    output reg                         o_discard,
    output reg  [15:0]                 o_refused_pushes, // pushes answered QUEUE_FULL, saturating
    // Motion commands (one-clock pulses) and the card's state they depend on
    output reg                         o_start,
    output reg                         o_hold,
    output reg                         o_resume,
    output reg                         o_abort,
    output reg                         o_rearm,
    input  wire                        i_idle,           // nothing moves: the step timing may change
    input  wire                        i_estop_latched,
    // Settings: to decas_step_stage (axis a at [a*TIMING_BITS +: TIMING_BITS]) and the governor
    output reg  [AXES*TIMING_BITS-1:0] o_step_len,
    output reg  [AXES*TIMING_BITS-1:0] o_step_space,
    output reg  [AXES*TIMING_BITS-1:0] o_dir_setup,
    output reg  [AXES*TIMING_BITS-1:0] o_dir_hold,
    output reg  [AXES-1:0]             o_step_invert,
    output reg  [AXES-1:0]             o_dir_invert,
    output reg  [7:0]                  o_override,       // feed override in percent
    output reg  [7:0]                  o_override_full,  // the override at which the profiles run as planned, percent
    output reg  [15:0]                 o_override_ramp,  // clocks per percent step of the effective override
    // What READ_STATUS reports
    input  wire [7:0]                  i_state,          // card state byte (bits defined by the card top)
    input  wire [15:0]                 i_crc_errors,     // decas_spi_link o_crc_errors
    input  wire [15:0]                 i_frame_errors,   // decas_spi_link o_frame_errors
    input  wire [15:0]                 i_tag,            // the running segment's tag
    input  wire [7:0]                  i_override_effective,  // E of the feed override, percent
    input  wire [AXES*32-1:0]          i_positions       // axis a at [a*32 +: 32]
);
    generate
        if (AXES < 1 || AXES > `DECAS_MAX_AXES) begin : g_bad_axes
            $error("decas_card_cmd: AXES must be 1 .. DECAS_MAX_AXES");
            decas_illegal_parameter_card_cmd_axes u_illegal ();
        end
        if (TIMING_BITS < 2 || TIMING_BITS > 16) begin : g_bad_timing_bits
            $error("decas_card_cmd: TIMING_BITS must be 2 .. 16");
            decas_illegal_parameter_card_cmd_timing_bits u_illegal ();
        end
        if (QUEUE_DEPTH_LOG2 < 2 || QUEUE_DEPTH_LOG2 > 14) begin : g_bad_queue_depth_log2
            $error("decas_card_cmd: QUEUE_DEPTH_LOG2 must be 2 .. 14");
            decas_illegal_parameter_card_cmd_queue_depth_log2 u_illegal ();
        end
        if (DEGREE < 0 || DEGREE > 255 || M_MAX < 0 || M_MAX > 255 || FRAC_BITS < 0 || FRAC_BITS > 255
            || MAX_PAYLOAD < 0 || MAX_PAYLOAD > 65535) begin : g_bad_info
            $error("decas_card_cmd: DEGREE, M_MAX, FRAC_BITS must fit a byte, MAX_PAYLOAD 16 bits (READ_INFO)");
            decas_illegal_parameter_card_cmd_info u_illegal ();
        end
    endgenerate

    localparam [7:0] CMD_NOP          = `DECAS_CARD_CMD_NOP;
    localparam [7:0] CMD_READ_STATUS  = `DECAS_CARD_CMD_READ_STATUS;
    localparam [7:0] CMD_WRITE_CONFIG = `DECAS_CARD_CMD_WRITE_CONFIG;
    localparam [7:0] CMD_PUSH         = `DECAS_CARD_CMD_PUSH;
    localparam [7:0] CMD_START        = `DECAS_CARD_CMD_START;
    localparam [7:0] CMD_HOLD         = `DECAS_CARD_CMD_HOLD;
    localparam [7:0] CMD_RESUME       = `DECAS_CARD_CMD_RESUME;
    localparam [7:0] CMD_OVERRIDE     = `DECAS_CARD_CMD_OVERRIDE;
    localparam [7:0] CMD_ABORT        = `DECAS_CARD_CMD_ABORT;
    localparam [7:0] CMD_REARM        = `DECAS_CARD_CMD_REARM;
    localparam [15:0] ONCE_ONLY_MASK  = `DECAS_CARD_ONCE_ONLY_MASK;
    localparam [7:0] CMD_READ_INFO    = `DECAS_CARD_CMD_READ_INFO;
    localparam [7:0] ST_OK            = `DECAS_CARD_STATUS_OK;
    localparam [7:0] ST_BAD_COMMAND   = `DECAS_CARD_STATUS_BAD_COMMAND;
    localparam [7:0] ST_QUEUE_FULL    = `DECAS_CARD_STATUS_QUEUE_FULL;
    localparam [7:0] ST_NOT_NOW       = `DECAS_CARD_STATUS_NOT_NOW;
    localparam [18:0] ENTRY_BYTES     = `DECAS_CARD_PUSH_ENTRY_BYTES;
    localparam [2:0] ENTRY_LAST_BYTE  = `DECAS_CARD_PUSH_ENTRY_BYTES - 1;
    localparam [7:0] FLAG_PORT        = `DECAS_CARD_PUSH_FLAG_PORT;
    localparam [7:0] FLAG_LAST        = `DECAS_CARD_PUSH_FLAG_LAST;
    localparam [15:0] CONFIG_LEN      = `DECAS_CARD_CONFIG_BYTES;
    localparam [15:0] OVERRIDE_LEN    = `DECAS_CARD_OVERRIDE_BYTES;
    localparam integer AXIS_SHIFT     = `DECAS_CARD_REG_AXIS_SHIFT;
    localparam [7:0] FIELD_MASK       = (8'd1 << AXIS_SHIFT) - 8'd1;
    localparam [7:0] REG_STEP_LEN     = `DECAS_CARD_REG_STEP_LEN;
    localparam [7:0] REG_STEP_SPACE   = `DECAS_CARD_REG_STEP_SPACE;
    localparam [7:0] REG_DIR_SETUP    = `DECAS_CARD_REG_DIR_SETUP;
    localparam [7:0] REG_DIR_HOLD     = `DECAS_CARD_REG_DIR_HOLD;
    localparam [7:0] REG_POLARITY     = `DECAS_CARD_REG_POLARITY;
    localparam [31:0] POL_STEP        = `DECAS_CARD_POLARITY_STEP_INVERT;
    localparam [31:0] POL_DIR         = `DECAS_CARD_POLARITY_DIR_INVERT;
    localparam [7:0] REG_OVERRIDE     = `DECAS_CARD_REG_OVERRIDE;
    localparam [31:0] OVERRIDE_MIN    = `DECAS_CARD_OVERRIDE_MIN;
    localparam [31:0] OVERRIDE_MAX    = `DECAS_CARD_OVERRIDE_MAX;
    localparam [7:0] OVERRIDE_RESET   = `DECAS_CARD_OVERRIDE_RESET;
    localparam [7:0] REG_FULL         = `DECAS_CARD_REG_OVERRIDE_FULL;
    localparam [31:0] FULL_MIN        = `DECAS_CARD_OVERRIDE_FULL_MIN;
    localparam [31:0] FULL_MAX        = `DECAS_CARD_OVERRIDE_FULL_MAX;
    localparam [7:0] FULL_RESET       = `DECAS_CARD_OVERRIDE_FULL_RESET;
    localparam [7:0] REG_RAMP         = `DECAS_CARD_REG_OVERRIDE_RAMP;
    localparam [31:0] RAMP_MIN        = `DECAS_CARD_OVERRIDE_RAMP_MIN;
    localparam [31:0] RAMP_MAX        = `DECAS_CARD_OVERRIDE_RAMP_MAX;
    localparam [15:0] RAMP_RESET      = `DECAS_CARD_OVERRIDE_RAMP_RESET;
    localparam integer STATUS_BYTES   = `DECAS_CARD_STATUS_HEAD_BYTES + AXES * `DECAS_CARD_STATUS_POSITION_BYTES;
    localparam [15:0] STATUS_LEN      = STATUS_BYTES[15:0];
    localparam integer SNAP_BITS      = 8 * STATUS_BYTES;
    localparam integer INFO_BYTES     = `DECAS_CARD_INFO_BYTES;  // <= STATUS_BYTES: the same register serves both
    localparam [15:0] INFO_LEN        = INFO_BYTES[15:0];
    localparam [31:0] INFO_MAGIC      = `DECAS_CARD_INFO_MAGIC;
    localparam [7:0]  INFO_VERSION    = `DECAS_CARD_INFO_VERSION;
    localparam [31:0] INFO_AXES = AXES, INFO_DEGREE = DEGREE, INFO_M_MAX = M_MAX, INFO_FRAC_BITS = FRAC_BITS,
                      INFO_QUEUE = QUEUE_DEPTH_LOG2, INFO_TIMING = TIMING_BITS, INFO_PAYLOAD = MAX_PAYLOAD;
    // a wire, not a localparam: Verilator 5.006 takes the parameters in a parameter's concatenation as unsized
    wire [8*INFO_BYTES-1:0] info_reply = {INFO_MAGIC[31:0], INFO_VERSION[7:0], INFO_DEGREE[7:0], INFO_AXES[7:0],
                                          INFO_M_MAX[7:0], INFO_FRAC_BITS[7:0], INFO_QUEUE[7:0], INFO_TIMING[7:0],
                                          INFO_PAYLOAD[15:0]};
    localparam [15:0] COUNT_MAX       = 16'hFFFF;

    // ---- the request as it arrives ----
    reg        r_bad_len;   // at the header: unknown command, or a length wrong for it
    reg        r_full;      // at the header: a PUSH with more entries than i_queue_free
    reg        r_staging;   // this PUSH's entries are written staged into the queue
    reg        r_bad_flags; // a PUSH entry had reserved flag bits set
    reg [2:0]  r_entry_pos; // payload bytes modulo the entry size
    reg [31:0] r_payload;   // the last four payload bytes (the value of WRITE_CONFIG, OVERRIDE)
    reg [7:0]  r_address;   // the fifth last (WRITE_CONFIG's address)
    // The last request answered after a good CRC, for repeats
    reg        r_last_valid;
    reg [7:0]  r_last_seq, r_last_cmd, r_last_status;
    reg [15:0] r_last_len;
    reg        r_repeat;    // at the header: this request repeats it (and may not run twice)

    wire is_push     = i_rx_cmd == CMD_PUSH;
    // the commands that must not run twice (LinkClient resends the others without asking)
    wire once_only   = i_rx_cmd[7:4] == 4'd0 && ONCE_ONLY_MASK[i_rx_cmd[3:0]];
    wire is_repeat   = once_only && r_last_valid && i_rx_seq == r_last_seq && i_rx_cmd == r_last_cmd
                       && i_rx_len == r_last_len;
    wire known_cmd   = i_rx_cmd <= CMD_READ_INFO;
    wire [15:0] right_len = i_rx_cmd == CMD_WRITE_CONFIG ? CONFIG_LEN : (i_rx_cmd == CMD_OVERRIDE ? OVERRIDE_LEN : 16'd0);
    // N entries fit when L <= 5 * free (L is a multiple of 5 or answered BAD_COMMAND anyway)
    wire [18:0] free_entries = {{(18 - QUEUE_DEPTH_LOG2){1'b0}}, i_queue_free};
    wire [18:0] free_bytes   = free_entries * ENTRY_BYTES;
    wire        push_fits  = {3'd0, i_rx_len} <= free_bytes;
    wire [7:0]  entry_flags = r_payload[31:24];  // when the entry's last byte arrives
    wire        entry_done  = i_rx_byte_valid && r_entry_pos == ENTRY_LAST_BYTE;

    // ---- the decision at o_rx_good ----
    // WRITE_CONFIG / OVERRIDE: the register and whether the value is allowed for it.
    wire [7:0]  cfg_address = i_rx_cmd == CMD_OVERRIDE ? REG_OVERRIDE : r_address;
    wire [31:0] cfg_value   = i_rx_cmd == CMD_OVERRIDE ? {24'd0, r_payload[7:0]} : r_payload;
    wire [7:0]  cfg_axis    = cfg_address >> AXIS_SHIFT;
    wire [7:0]  cfg_field   = cfg_address & FIELD_MASK;
    wire        cfg_is_override = cfg_address == REG_OVERRIDE;
    wire        cfg_is_axis = !cfg_is_override && {24'd0, cfg_axis} < AXES && cfg_field <= REG_POLARITY;
    wire        cfg_fits    = cfg_field == REG_POLARITY ? cfg_value <= (POL_STEP | POL_DIR) : (cfg_value >> TIMING_BITS) == 32'd0;
    wire        cfg_is_full = cfg_address == REG_FULL;
    wire        cfg_is_ramp = cfg_address == REG_RAMP;
    wire        cfg_ok      = cfg_is_override ? cfg_value >= OVERRIDE_MIN && cfg_value <= OVERRIDE_MAX
                            : cfg_is_full ? cfg_value >= FULL_MIN && cfg_value <= FULL_MAX
                            : cfg_is_ramp ? cfg_value >= RAMP_MIN && cfg_value <= RAMP_MAX
                            : cfg_is_axis && cfg_fits;
    wire        is_config   = i_rx_cmd == CMD_WRITE_CONFIG || i_rx_cmd == CMD_OVERRIDE;

    wire bad = r_bad_len || (is_push && (r_bad_flags || r_entry_pos != 3'd0)) || (is_config && !cfg_ok);
    wire estop_exempt = i_rx_cmd == CMD_READ_STATUS || i_rx_cmd == CMD_READ_INFO || i_rx_cmd == CMD_NOP
                        || i_rx_cmd == CMD_ABORT || i_rx_cmd == CMD_REARM;
    wire not_now = (i_estop_latched && !estop_exempt) || (is_config && (cfg_is_axis || cfg_is_full || cfg_is_ramp) && !i_idle);
    wire [7:0] verdict = r_repeat ? r_last_status
                       : (bad ? ST_BAD_COMMAND : (not_now ? ST_NOT_NOW : (is_push && r_full ? ST_QUEUE_FULL : ST_OK)));
    wire done = i_rx_good && verdict == ST_OK && !r_repeat;  // the command takes effect

    // ---- READ_STATUS: the snapshot, big-endian, axis 0 first ----
    reg [SNAP_BITS-1:0] status_now;
    integer a;
    always @(*) begin
        status_now = {SNAP_BITS{1'b0}};
        status_now[SNAP_BITS-1 -: 8 * `DECAS_CARD_STATUS_HEAD_BYTES] =
            {i_state, {{(15 - QUEUE_DEPTH_LOG2){1'b0}}, i_queue_level}, {{(15 - QUEUE_DEPTH_LOG2){1'b0}}, i_queue_free},
             i_crc_errors, i_frame_errors, o_refused_pushes, i_tag, i_override_effective};
        for (a = 0; a < AXES; a = a + 1)
            status_now[(AXES - 1 - a) * 32 +: 32] = i_positions[a * 32 +: 32];
    end
    reg [SNAP_BITS-1:0] r_snapshot;
    reg [7:0] snapshot_byte;  // the byte at i_tx_index (0 past the end)
    integer k;
    always @(*) begin
        snapshot_byte = 8'h00;
        for (k = 0; k < STATUS_BYTES; k = k + 1)
            if ({16'd0, i_tx_index} == k) snapshot_byte = r_snapshot[(STATUS_BYTES - 1 - k) * 8 +: 8];
    end

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_bad_len <= 1'b0; r_full <= 1'b0; r_staging <= 1'b0; r_bad_flags <= 1'b0;
            r_entry_pos <= 3'd0; r_payload <= 32'd0; r_address <= 8'd0;
            r_snapshot <= {SNAP_BITS{1'b0}};
            r_last_valid <= 1'b0; r_last_seq <= 8'd0; r_last_cmd <= 8'd0; r_last_status <= 8'd0; r_last_len <= 16'd0;
            r_repeat <= 1'b0;
            o_tx_status <= ST_OK; o_tx_len <= 16'd0; o_tx_byte <= 8'h00;
            o_wr_valid <= 1'b0; o_wr_word <= 32'd0; o_wr_port <= 1'b0; o_wr_last <= 1'b0;
            o_commit <= 1'b0; o_discard <= 1'b0; o_refused_pushes <= 16'd0;
            o_start <= 1'b0; o_hold <= 1'b0; o_resume <= 1'b0; o_abort <= 1'b0; o_rearm <= 1'b0;
            o_step_len <= {AXES*TIMING_BITS{1'b0}}; o_step_space <= {AXES*TIMING_BITS{1'b0}};
            o_dir_setup <= {AXES*TIMING_BITS{1'b0}}; o_dir_hold <= {AXES*TIMING_BITS{1'b0}};
            o_step_invert <= {AXES{1'b0}}; o_dir_invert <= {AXES{1'b0}};
            o_override <= OVERRIDE_RESET;
            o_override_full <= FULL_RESET;
            o_override_ramp <= RAMP_RESET;
        end else begin
            o_tx_byte <= snapshot_byte;
            o_wr_valid <= 1'b0;
            o_commit <= 1'b0; o_discard <= 1'b0;
            o_start <= 1'b0; o_hold <= 1'b0; o_resume <= 1'b0; o_abort <= 1'b0; o_rearm <= 1'b0;
            if (i_rx_header) begin
                r_bad_len   <= !known_cmd || (i_rx_cmd == CMD_PUSH ? i_rx_len == 16'd0 : i_rx_len != right_len);
                r_full      <= !push_fits;
                r_repeat    <= is_repeat;
                r_staging   <= i_rx_cmd == CMD_PUSH && i_rx_len != 16'd0 && push_fits && !is_repeat;
                r_bad_flags <= 1'b0;
                r_entry_pos <= 3'd0;
            end
            if (i_rx_byte_valid) begin
                r_payload   <= {r_payload[23:0], i_rx_byte};
                r_address   <= r_payload[31:24];
                r_entry_pos <= r_entry_pos == ENTRY_LAST_BYTE ? 3'd0 : r_entry_pos + 3'd1;
            end
            if (entry_done) begin
                if ((entry_flags & ~(FLAG_PORT | FLAG_LAST)) != 8'd0) r_bad_flags <= 1'b1;
                o_wr_valid <= r_staging;
                o_wr_word  <= {r_payload[23:0], i_rx_byte};
                o_wr_port  <= (entry_flags & FLAG_PORT) != 8'd0;
                o_wr_last  <= (entry_flags & FLAG_LAST) != 8'd0;
            end
            // the outcome: a staged push is committed only when it is done
            if ((i_rx_good || i_rx_crc_error || i_rx_abort) && r_staging) begin
                r_staging <= 1'b0;
                o_commit  <= done;
                o_discard <= !done;
            end
            if (i_rx_good) begin
                o_tx_status <= verdict;
                if (!r_repeat) begin  // the request answered; a repeat keeps the one it repeats
                    r_last_valid <= 1'b1; r_last_seq <= i_rx_seq; r_last_cmd <= i_rx_cmd; r_last_len <= i_rx_len;
                    r_last_status <= verdict;
                end
                o_tx_len    <= !done ? 16'd0 : (i_rx_cmd == CMD_READ_STATUS ? STATUS_LEN
                                                 : (i_rx_cmd == CMD_READ_INFO ? INFO_LEN : 16'd0));
                if (is_push && verdict == ST_QUEUE_FULL && !r_repeat && o_refused_pushes != COUNT_MAX)
                    o_refused_pushes <= o_refused_pushes + 16'd1;
            end
            if (done) begin
                if (i_rx_cmd == CMD_READ_STATUS) r_snapshot <= status_now;
                if (i_rx_cmd == CMD_READ_INFO) r_snapshot <= {info_reply, {(SNAP_BITS - 8 * INFO_BYTES){1'b0}}};
                o_start  <= i_rx_cmd == CMD_START;
                o_hold   <= i_rx_cmd == CMD_HOLD;
                o_resume <= i_rx_cmd == CMD_RESUME;
                o_abort  <= i_rx_cmd == CMD_ABORT;
                o_rearm  <= i_rx_cmd == CMD_REARM;
                if (is_config && cfg_is_override) o_override <= cfg_value[7:0];
                if (is_config && cfg_is_full) o_override_full <= cfg_value[7:0];
                if (is_config && cfg_is_ramp) o_override_ramp <= cfg_value[15:0];
                for (a = 0; a < AXES; a = a + 1)
                    if (is_config && cfg_is_axis && {24'd0, cfg_axis} == a) begin
                        if (cfg_field == REG_STEP_LEN)   o_step_len[a * TIMING_BITS +: TIMING_BITS]   <= cfg_value[TIMING_BITS-1:0];
                        if (cfg_field == REG_STEP_SPACE) o_step_space[a * TIMING_BITS +: TIMING_BITS] <= cfg_value[TIMING_BITS-1:0];
                        if (cfg_field == REG_DIR_SETUP)  o_dir_setup[a * TIMING_BITS +: TIMING_BITS]  <= cfg_value[TIMING_BITS-1:0];
                        if (cfg_field == REG_DIR_HOLD)   o_dir_hold[a * TIMING_BITS +: TIMING_BITS]   <= cfg_value[TIMING_BITS-1:0];
                        if (cfg_field == REG_POLARITY) begin
                            o_step_invert[a] <= (cfg_value & POL_STEP) != 32'd0;
                            o_dir_invert[a]  <= (cfg_value & POL_DIR) != 32'd0;
                        end
                    end
            end
        end
    end
`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job card_cmd). The link's outputs are free but keep its
    // protocol (assumed): one event per clock, outcomes only in an open frame, the header's
    // fields held. A shadow of the frame (its command, whether the push fits, as 5 * free
    // against L at the header, the writes it staged) checks the unit's decisions.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);

    reg        f_open;       // a frame had its header and no outcome yet
    reg [7:0]  f_cmd;
    reg [15:0] f_len;
    reg        f_refused;    // a PUSH whose entries did not fit at its header
    reg        f_accepted;   // a PUSH with a non-zero length that fitted
    reg [15:0] f_writes;     // writes staged in this frame
    reg [15:0] f_free;       // i_queue_free at the header
    reg [15:0] f_bytes;      // payload bytes of this frame so far
    reg [7:0]  f_seq;
    // the shadow's own record of the last request answered after a good CRC, and whether this
    // frame repeats it (a repeat is never run)
    reg        f_last_valid, f_repeat;
    reg [7:0]  f_last_seq, f_last_cmd;
    reg [15:0] f_last_len;
    wire f_once_only = i_rx_cmd == CMD_PUSH || i_rx_cmd == CMD_START || i_rx_cmd == CMD_HOLD || i_rx_cmd == CMD_RESUME
                       || i_rx_cmd == CMD_OVERRIDE || i_rx_cmd == CMD_ABORT || i_rx_cmd == CMD_REARM;
    wire f_repeat_now = f_once_only && f_last_valid && i_rx_seq == f_last_seq && i_rx_cmd == f_last_cmd
                        && i_rx_len == f_last_len;
    wire f_outcome = i_rx_good || i_rx_crc_error || i_rx_abort;
    always @(*) begin
        assume({2'b0, i_rx_header} + {2'b0, i_rx_byte_valid} + {2'b0, i_rx_good} + {2'b0, i_rx_crc_error}
               + {2'b0, i_rx_abort} <= 3'd1);
        if (!f_open) assume(!i_rx_byte_valid && !i_rx_good && !i_rx_crc_error);
        if (f_open) assume(i_rx_cmd == f_cmd && i_rx_len == f_len && i_rx_seq == f_seq && !i_rx_header);
        if (i_rx_byte_valid) assume(f_bytes < f_len);
        if (i_rx_good || i_rx_crc_error) assume(f_bytes == f_len);
    end
    always @(posedge i_clk) begin
        if (i_reset) begin
            f_open <= 1'b0; f_writes <= 16'd0; f_refused <= 1'b0; f_accepted <= 1'b0;
            f_last_valid <= 1'b0; f_repeat <= 1'b0;
        end else begin
            if (i_rx_good && !f_repeat) begin
                f_last_valid <= 1'b1; f_last_seq <= i_rx_seq; f_last_cmd <= i_rx_cmd; f_last_len <= i_rx_len;
            end
            if (i_rx_header) begin
                f_open <= 1'b1; f_cmd <= i_rx_cmd; f_len <= i_rx_len; f_seq <= i_rx_seq; f_writes <= 16'd0; f_bytes <= 16'd0;
                f_repeat <= f_repeat_now;
                f_free <= {{(15 - QUEUE_DEPTH_LOG2){1'b0}}, i_queue_free};
                f_refused  <= i_rx_cmd == CMD_PUSH && {16'd0, i_rx_len} > 32'd5 * {{(31 - QUEUE_DEPTH_LOG2){1'b0}}, i_queue_free};
                f_accepted <= i_rx_cmd == CMD_PUSH && i_rx_len != 16'd0 && !f_repeat_now
                              && {16'd0, i_rx_len} <= 32'd5 * {{(31 - QUEUE_DEPTH_LOG2){1'b0}}, i_queue_free};
            end
            if (f_outcome) begin
                f_open <= 1'b0; f_refused <= 1'b0; f_accepted <= 1'b0; f_repeat <= 1'b0;
            end
            if (o_wr_valid) f_writes <= f_writes + 16'd1;
            if (i_rx_byte_valid) f_bytes <= f_bytes + 16'd1;
        end
    end
    // the state the induction needs: the unit's view of the frame is the shadow's
    always @(*) if (f_past_valid && !i_reset) begin
        assert(r_staging == (f_open && f_accepted));
        if (f_open && f_cmd == CMD_PUSH) assert(r_full == f_refused);
        if (f_open) assert(r_repeat == f_repeat);
        assert(r_last_valid == f_last_valid);
        if (f_last_valid) assert(r_last_seq == f_last_seq && r_last_cmd == f_last_cmd && r_last_len == f_last_len);
        if (f_open) assert(r_entry_pos < 3'd5 && f_bytes <= f_len);
        if (f_accepted) assert(f_open && f_cmd == CMD_PUSH && f_len != 16'd0 && {16'd0, f_len} <= 32'd5 * {16'd0, f_free}
                               && 32'd5 * ({16'd0, f_writes} + {31'd0, o_wr_valid}) + {29'd0, r_entry_pos} == {16'd0, f_bytes});
        if (f_refused) assert(f_open && f_cmd == CMD_PUSH && {16'd0, f_len} > 32'd5 * {16'd0, f_free});
        if (!f_accepted) assert(!o_wr_valid);
    end
    reg f_live = 1'b0;
    reg f_good_before, f_crc_before, f_abort_before, f_staging_before, f_push_before, f_config_before, f_done_before;
    reg f_repeat_before;
    reg [15:0] f_writes_before, f_len_before;
    reg [4*AXES*TIMING_BITS-1:0] f_timing_before;
    reg [2*AXES-1:0] f_invert_before;
    reg [7:0]  f_override_before, f_full_before;
    reg [15:0] f_ramp_before;
    reg        f_estop_before, f_idle_before;
    always @(posedge i_clk) begin
        f_live           <= f_past_valid && !i_reset;
        f_good_before    <= i_rx_good;
        f_crc_before     <= i_rx_crc_error;
        f_abort_before   <= i_rx_abort;
        f_staging_before <= f_accepted && f_open;
        f_push_before    <= f_open && f_cmd == CMD_PUSH;
        f_config_before  <= f_open && (f_cmd == CMD_WRITE_CONFIG || f_cmd == CMD_OVERRIDE);
        f_done_before    <= done;
        f_repeat_before  <= f_open && f_repeat;
        f_writes_before  <= f_writes + {15'd0, o_wr_valid};
        f_len_before     <= f_len;
        f_timing_before  <= {o_step_len, o_step_space, o_dir_setup, o_dir_hold};
        f_invert_before  <= {o_step_invert, o_dir_invert};
        f_override_before <= o_override;
        f_full_before    <= o_override_full;
        f_ramp_before    <= o_override_ramp;
        f_estop_before   <= i_estop_latched;
        f_idle_before    <= i_idle;
    end
    always @(*) if (f_live && !i_reset) begin
        // a commit only after o_rx_good of an accepted push whose entries all were staged
        if (o_commit) assert(f_good_before && f_push_before && f_staging_before && !f_estop_before
                             && {f_writes_before, 2'b00} + {2'b00, f_writes_before} == {2'b00, f_len_before});
        // a discard after every other outcome of a push that staged, never without one
        if ((f_crc_before || f_abort_before) && f_staging_before) assert(o_discard && !o_commit);
        if (f_good_before && f_staging_before) assert(o_commit != o_discard);
        if (o_discard) assert(f_staging_before && (f_good_before || f_crc_before || f_abort_before));
        // the settings change only on a good WRITE_CONFIG / OVERRIDE that was done
        if ({o_step_len, o_step_space, o_dir_setup, o_dir_hold} != f_timing_before
            || {o_step_invert, o_dir_invert} != f_invert_before || o_override != f_override_before
            || o_override_full != f_full_before || o_override_ramp != f_ramp_before)
            assert(f_good_before && f_config_before && f_done_before);
        // FULL and RAMP, like the step timing, change only while idle
        if (o_override_full != f_full_before || o_override_ramp != f_ramp_before) assert(f_idle_before);
        // a repeat is answered, never run: no pulse, no commit
        if (f_good_before && f_repeat_before)
            assert(!o_start && !o_hold && !o_resume && !o_abort && !o_rearm && !o_commit && !f_done_before);
        // at most one command pulse per clock
        assert({1'b0, o_start} + {1'b0, o_hold} + {1'b0, o_resume} + {1'b0, o_abort} + {1'b0, o_rearm} <= 3'd1);
        // the override stays in its range
        assert(o_override >= OVERRIDE_MIN[7:0] && o_override <= OVERRIDE_MAX[7:0]);
        assert(o_override_full >= FULL_MIN[7:0] && o_override_full <= FULL_MAX[7:0]);
        assert(o_override_ramp != 16'd0);
    end
    // no staged write when the push was refused, and never more than the free entries
    always @(*) if (f_past_valid && !i_reset) begin
        if (o_wr_valid) assert(f_open && f_accepted && f_writes < f_free);
        cover(o_commit);
        cover(o_discard && f_crc_before);
        cover(o_refused_pushes == 16'd1);
        cover(o_override != OVERRIDE_RESET && f_live);
        cover(o_override_full != FULL_RESET && f_live);
        cover(f_live && f_good_before && f_repeat_before);  // a repeat answered
    end
`endif
endmodule
