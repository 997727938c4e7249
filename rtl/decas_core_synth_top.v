// decas_core_synth_top -- few-pin board wrapper of decas_core, for synthesis figures and a
// first bring-up on the iCEBreaker (UP5K) and the iCE40-HX8K breakout board.
//
// decas_core has ~60 ports; this wrapper gives it a handful of pins (constraints/*.pcf):
//   * load stream: a serial bit stream, i_ld_sdi sampled on each rising edge of i_ld_sclk
//     (both synchronised to i_clk, so i_ld_sclk must be slower than i_clk/4), least
//     significant bit of each load word (DECAS_LOAD_WORD_BITS = 32 bits) first; every 32 bits
//     form one word offered to the core. The host must wait for o_ld_ready high before the first bit of a word and may send
//     a word only while o_ld_ready is high (one word of slack is held in the wrapper).
//     i_ld_last (synchronised like i_ld_sdi, sampled with a word's last bit) is high while the
//     host sends the last word of an image: the core's load framing (docs/rtl.md). The wrapper
//     shows a rejected frame on the fault LED (o_ld_errors has no pins of its own here).
//   * iteration enable: i_ce_pin (synchronised), gated by a divider: one iteration every
//     CE_DIV clocks while i_ce_pin is high (CE_DIV = 1: every clock).
//   * outputs: the core's registered step/dir per axis, tick, last-of-segment, pending,
//     ready; the tag (DECAS_HDR_TAG_BITS = 16 bits) reduced to its parity (keeps the tag logic in the netlist);
//     busy and fault (a core fault or a rejected load frame) on the two board LEDs (active
//     low, as on the iCEBreaker).
//   * reset: i_btn_n (active-low button), synchronised, drives the core's i_reset.
//   * i_uart_rx / o_uart_tx: the host link pins of a motion card, reserved (not used yet;
//     o_uart_tx idles high).
//
// Parameters: DEGREE, AXES, M_MAX, MODE, FRAC_BITS, WEIGHT_BITS, FAST_VEL_CHECK as decas_core
// (passed through; FRAC_BITS default 0, the synthesised core; WEIGHT_BITS matters in rational mode
// only; FAST_VEL_CHECK to the parallel core only); CE_DIV >= 1;
// DATAPATH: DECAS_DATAPATH_PARALLEL (0, default: decas_core, one iteration per clock) or
// DECAS_DATAPATH_SERIAL (1: decas_serial_core, exact mode only, its registers in block RAM and
// one iteration every CLOCKS_PER_ITERATION clocks; the run pin then starts an iteration whenever
// the core is ready, CE_DIV gating it as before).
`default_nettype none
`include "decas_defs.vh"

module decas_core_synth_top #(
    parameter integer DEGREE = 3,   // see decas_core
    parameter integer AXES   = 3,   // see decas_core
    parameter integer M_MAX  = 20,  // see decas_core
    parameter integer MODE   = 0,   // see decas_core
    parameter integer FRAC_BITS = 0, // see decas_core
    parameter integer WEIGHT_BITS = `DECAS_DEFAULT_WEIGHT_BITS, // see decas_core
    parameter integer FAST_VEL_CHECK = 1, // see decas_core (the parallel datapath; the serial core ignores it)
    parameter integer CE_DIV = 1,   // iterations at most every CE_DIV clocks (1 .. 2^16)
    parameter integer DATAPATH = `DECAS_DATAPATH_PARALLEL  // decas_core or decas_serial_core
) (
    input  wire            i_clk,
    input  wire            i_btn_n,       // reset button, active low
    input  wire            i_ld_sdi,      // load stream: serial data
    input  wire            i_ld_sclk,     // load stream: bit clock (sampled)
    input  wire            i_ld_last,     // load stream: high during the last word of an image
    input  wire            i_ce_pin,      // run (iterate) while high
    input  wire            i_uart_rx,     // reserved host link
    output wire            o_uart_tx,     // reserved host link (idle high)
    output wire [AXES-1:0] o_step,
    output wire [AXES-1:0] o_dir,
    output wire            o_tick,
    output wire            o_seg_last,
    output wire            o_pending,
    output wire            o_ld_ready,
    output wire            o_tag_parity,
    output wire            o_led_busy_n,  // LED on while a segment is active
    output wire            o_led_fault_n  // LED on after a core fault or a rejected load frame
);
    generate
        if (CE_DIV < 1 || CE_DIV > 65536) begin : g_bad_ce_div
            $error("decas_core_synth_top: CE_DIV must be 1 .. 65536");
            decas_illegal_parameter_CE_DIV u_illegal ();
        end
        if (DATAPATH != `DECAS_DATAPATH_PARALLEL && DATAPATH != `DECAS_DATAPATH_SERIAL) begin : g_bad_datapath
            $error("decas_core_synth_top: DATAPATH must be DECAS_DATAPATH_PARALLEL or DECAS_DATAPATH_SERIAL");
            decas_illegal_parameter_DATAPATH u_illegal ();
        end
        if (DATAPATH == `DECAS_DATAPATH_SERIAL && MODE != `DECAS_MODE_EXACT) begin : g_bad_serial_mode
            $error("decas_core_synth_top: the serial datapath has exact mode only");
            decas_illegal_parameter_DATAPATH_MODE u_illegal ();
        end
    endgenerate

    localparam integer WB = `DECAS_LOAD_WORD_BITS;  // bits of one load word
    localparam integer TB = `DECAS_HDR_TAG_BITS;    // bits of the tag
    localparam integer BW = $clog2(WB);             // bit counter of the serial receiver
    localparam integer IB = 32;                     // width of a Verilog integer
    localparam [IB-1:0] LAST_BIT_I = WB - 1;        // index of a word's last bit
    localparam [BW-1:0] LAST_BIT = LAST_BIT_I[BW-1:0];
    generate
        // The bit counter wraps from WB-1 to 0 by overflow: WB must be a power of two.
        if (WB < 2 || (1 << BW) != WB) begin : g_bad_word_bits
            $error("decas_core_synth_top: DECAS_LOAD_WORD_BITS must be a power of two >= 2");
            decas_illegal_word_bits_synth_top u_illegal ();
        end
    endgenerate

    // ---------------------------------------------------------------- synchronisers, reset
    reg [1:0] r_btn_sync  = 2'b00;
    reg [2:0] r_sclk_sync = 3'b000;
    reg [1:0] r_sdi_sync  = 2'b00;
    reg [1:0] r_last_sync = 2'b00;
    reg [1:0] r_ce_sync   = 2'b00;
    always @(posedge i_clk) begin
        r_btn_sync  <= {r_btn_sync[0], i_btn_n};
        r_sclk_sync <= {r_sclk_sync[1:0], i_ld_sclk};
        r_sdi_sync  <= {r_sdi_sync[0], i_ld_sdi};
        r_last_sync <= {r_last_sync[0], i_ld_last};
        r_ce_sync   <= {r_ce_sync[0], i_ce_pin};
    end
    wire reset = ~r_btn_sync[1];
    wire bit_strobe = r_sclk_sync[1] & ~r_sclk_sync[2];

    // ---------------------------------------------------------------- serial to words
    reg  [WB-2:0] r_shift;  // bits 0 .. WB-2 of the word being received
    reg  [BW-1:0] r_bits;   // bits of the word received so far (mod WB)
    reg  [WB-1:0] r_word;
    reg         r_word_last;
    reg         r_word_valid;
    wire        core_ready;
    always @(posedge i_clk) begin
        if (reset) begin
            r_shift      <= {(WB-1){1'b0}};
            r_bits       <= {BW{1'b0}};
            r_word       <= {WB{1'b0}};
            r_word_last  <= 1'b0;
            r_word_valid <= 1'b0;
        end else begin
            if (r_word_valid && core_ready) r_word_valid <= 1'b0;
            if (bit_strobe) begin
                r_shift <= {r_sdi_sync[1], r_shift[WB-2:1]};
                r_bits  <= r_bits + 1'b1;
                if (r_bits == LAST_BIT) begin
                    r_word       <= {r_sdi_sync[1], r_shift};
                    r_word_last  <= r_last_sync[1];
                    r_word_valid <= 1'b1;
                end
            end
        end
    end

    // ---------------------------------------------------------------- iteration enable
    wire ce;
    generate
        if (CE_DIV == 1) begin : g_ce_every
            assign ce = r_ce_sync[1];
        end else begin : g_ce_div
            reg [15:0] r_div;
            always @(posedge i_clk) begin
                if (reset || {16'd0, r_div} == CE_DIV - 1) r_div <= 16'd0;
                else r_div <= r_div + 16'd1;
            end
            assign ce = r_ce_sync[1] && (r_div == 16'd0);
        end
    endgenerate

    // ---------------------------------------------------------------- the core
    wire [TB-1:0] tag;
    wire        busy;
    wire        fault;
    /* verilator lint_off UNUSEDSIGNAL */ // the fault reason has no pin on this board (the LED shows o_fault)
    wire [`DECAS_FAULT_CODE_BITS-1:0] fault_code;
    /* verilator lint_on UNUSEDSIGNAL */
    wire [`DECAS_LD_ERROR_COUNT_BITS-1:0] ld_errors;
    /* verilator lint_off UNUSEDSIGNAL */ // reserved host link, not used by this wrapper yet
    wire        unused_uart_rx = i_uart_rx;
    /* verilator lint_on UNUSEDSIGNAL */

    /* verilator lint_off UNUSEDSIGNAL */ // the feed governor's inputs: this wrapper has no governor (decas_governed_synth_top has)
    wire                          unused_activate;
    wire [AXES*(DEGREE*M_MAX+FRAC_BITS+2)-1:0] unused_d1;
    wire [M_MAX:0]                unused_m_onehot;
    /* verilator lint_on UNUSEDSIGNAL */
    generate
        if (DATAPATH == `DECAS_DATAPATH_SERIAL) begin : g_serial
            /* verilator lint_off UNUSEDSIGNAL */ // the run pin starts iterations; readiness has no pin
            wire iter_ready;
            /* verilator lint_on UNUSEDSIGNAL */
            decas_serial_core #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS)) u_core (
                .i_clk       (i_clk),
                .i_reset     (reset),
                .i_ld_valid  (r_word_valid),
                .o_ld_ready  (core_ready),
                .i_ld_data   (r_word),
                .i_ld_last   (r_word_last),
                .i_ce        (ce),
                .o_iter_ready(iter_ready),
                .o_tick      (o_tick),
                .o_step      (o_step),
                .o_dir       (o_dir),
                .o_tag       (tag),
                .o_seg_last  (o_seg_last),
                .o_busy      (busy),
                .o_pending   (o_pending),
                .o_fault     (fault),
                .o_fault_code(fault_code),
                .o_ld_errors (ld_errors),
                .o_activate  (unused_activate),
                .o_d1        (unused_d1),
                .o_m_onehot  (unused_m_onehot)
            );
        end else begin : g_parallel
            decas_core #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .MODE(MODE), .FRAC_BITS(FRAC_BITS),
                         .WEIGHT_BITS(WEIGHT_BITS), .FAST_VEL_CHECK(FAST_VEL_CHECK)) u_core (
                .i_clk     (i_clk),
                .i_reset   (reset),
                .i_ld_valid(r_word_valid),
                .o_ld_ready(core_ready),
                .i_ld_data (r_word),
                .i_ld_last (r_word_last),
                .i_ce      (ce),
                .o_tick    (o_tick),
                .o_step    (o_step),
                .o_dir     (o_dir),
                .o_tag     (tag),
                .o_seg_last(o_seg_last),
                .o_busy    (busy),
                .o_pending (o_pending),
                .o_fault   (fault),
                .o_fault_code(fault_code),
                .o_ld_errors (ld_errors),
                .o_activate  (unused_activate),
                .o_d1        (unused_d1),
                .o_m_onehot  (unused_m_onehot)
            );
        end
    endgenerate

    assign o_ld_ready    = core_ready & ~r_word_valid;
    assign o_tag_parity  = ^tag;
    assign o_led_busy_n  = ~busy;
    assign o_led_fault_n = ~(fault | (|ld_errors));
    assign o_uart_tx     = 1'b1;
endmodule

`default_nettype wire
