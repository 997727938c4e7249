// decas_governed_synth_top -- few-pin board wrapper of decas_governed_core (decas_core exact
// under the feed governor, docs/governor.md), for synthesis figures and bring-up on the
// iCEBreaker (UP5K) and the iCE40-HX8K breakout board; pins in constraints/*.pcf (the same
// pins as decas_core_synth_top, plus i_ld_sel).
//
//   * load streams: one serial bit stream as in decas_core_synth_top (i_ld_sdi sampled on each
//     rising edge of i_ld_sclk, both synchronised, least significant bit first, 32 bits per
//     word, i_ld_last with the last word of an image or profile); i_ld_sel (synchronised,
//     sampled with a word's last bit like i_ld_last) says where the word goes: 0 the core's
//     segment images, 1 the governor's segment profiles (docs/governor.md 4). o_ld_ready is
//     the readiness of the port i_ld_sel currently selects; one word of slack in the wrapper.
//   * i_ce_pin (synchronised) is the governed core's i_enable: the governor runs while high.
//   * outputs: step/dir per axis, tick, last-of-segment, pending (image), ready, the tag's
//     parity; LEDs: busy, fault (core fault, governor fault or a rejected frame on either
//     port), active low.
//   * reset: i_btn_n (active low, synchronised). i_uart_rx / o_uart_tx reserved (tx idles high).
//
// Parameters: DEGREE, AXES, M_MAX, FRAC_BITS, DATAPATH as decas_governed_core (FRAC_BITS
// default 0; DATAPATH = DECAS_DATAPATH_SERIAL puts the serial core under the governor).
`default_nettype none
`include "decas_defs.vh"

module decas_governed_synth_top #(
    parameter integer DEGREE = 3,   // see decas_core
    parameter integer AXES   = 3,   // see decas_core
    parameter integer M_MAX  = 20,  // see decas_core
    parameter integer FRAC_BITS = 0, // see decas_core
    parameter integer DATAPATH = `DECAS_DATAPATH_PARALLEL  // see decas_governed_core
) (
    input  wire            i_clk,
    input  wire            i_btn_n,       // reset button, active low
    input  wire            i_ld_sdi,      // load stream: serial data
    input  wire            i_ld_sclk,     // load stream: bit clock (sampled)
    input  wire            i_ld_last,     // load stream: high during the last word of an image or profile
    input  wire            i_ld_sel,      // load stream: 0 image word, 1 profile word
    input  wire            i_ce_pin,      // governor enable: run while high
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
    output wire            o_led_fault_n  // LED on after a fault or a rejected frame
);
    localparam integer WB = `DECAS_LOAD_WORD_BITS;  // bits of one load word
    localparam integer TB = `DECAS_HDR_TAG_BITS;    // bits of the tag
    localparam integer BW = $clog2(WB);             // bit counter of the serial receiver
    localparam integer IB = 32;                     // width of a Verilog integer
    localparam [IB-1:0] LAST_BIT_I = WB - 1;        // index of a word's last bit
    localparam [BW-1:0] LAST_BIT = LAST_BIT_I[BW-1:0];
    localparam integer VW = `DECAS_GOV_NORM_FRAC_BITS + AXES + `DECAS_GOV_BUDGET_SHIFT;
    localparam integer GBW = VW + $clog2(1 + (AXES-1)*`DECAS_GOV_CORDIC_STAGES + 2) + 1;
    localparam integer NW = `DECAS_GOV_NORM_FRAC_BITS + AXES + 2;
    generate
        // The bit counter wraps from WB-1 to 0 by overflow: WB must be a power of two.
        if (WB < 2 || (1 << BW) != WB) begin : g_bad_word_bits
            $error("decas_governed_synth_top: DECAS_LOAD_WORD_BITS must be a power of two >= 2");
            decas_illegal_word_bits_synth_top u_illegal ();
        end
    endgenerate

    // ---------------------------------------------------------------- synchronisers, reset
    reg [1:0] r_btn_sync  = 2'b00;
    reg [2:0] r_sclk_sync = 3'b000;
    reg [1:0] r_sdi_sync  = 2'b00;
    reg [1:0] r_last_sync = 2'b00;
    reg [1:0] r_sel_sync  = 2'b00;
    reg [1:0] r_ce_sync   = 2'b00;
    always @(posedge i_clk) begin
        r_btn_sync  <= {r_btn_sync[0], i_btn_n};
        r_sclk_sync <= {r_sclk_sync[1:0], i_ld_sclk};
        r_sdi_sync  <= {r_sdi_sync[0], i_ld_sdi};
        r_last_sync <= {r_last_sync[0], i_ld_last};
        r_sel_sync  <= {r_sel_sync[0], i_ld_sel};
        r_ce_sync   <= {r_ce_sync[0], i_ce_pin};
    end
    wire reset = ~r_btn_sync[1];
    wire bit_strobe = r_sclk_sync[1] & ~r_sclk_sync[2];

    // ---------------------------------------------------------------- serial to words
    reg  [WB-2:0] r_shift;  // bits 0 .. WB-2 of the word being received
    reg  [BW-1:0] r_bits;   // bits of the word received so far (mod WB)
    reg  [WB-1:0] r_word;
    reg           r_word_last;
    reg           r_word_sel;   // the word is a profile word
    reg           r_word_valid;
    wire          core_ready;
    wire          gv_ready;
    wire          word_ready = r_word_sel ? gv_ready : core_ready;
    always @(posedge i_clk) begin
        if (reset) begin
            r_shift      <= {(WB-1){1'b0}};
            r_bits       <= {BW{1'b0}};
            r_word       <= {WB{1'b0}};
            r_word_last  <= 1'b0;
            r_word_sel   <= 1'b0;
            r_word_valid <= 1'b0;
        end else begin
            if (r_word_valid && word_ready) r_word_valid <= 1'b0;
            if (bit_strobe) begin
                r_shift <= {r_sdi_sync[1], r_shift[WB-2:1]};
                r_bits  <= r_bits + 1'b1;
                if (r_bits == LAST_BIT) begin
                    r_word       <= {r_sdi_sync[1], r_shift};
                    r_word_last  <= r_last_sync[1];
                    r_word_sel   <= r_sel_sync[1];
                    r_word_valid <= 1'b1;
                end
            end
        end
    end

    // ---------------------------------------------------------------- the governed core
    wire [TB-1:0] tag;
    wire          busy;
    wire          fault;
    wire          gv_fault;
    wire [`DECAS_LD_ERROR_COUNT_BITS-1:0] ld_errors;
    wire [`DECAS_LD_ERROR_COUNT_BITS-1:0] gv_ld_errors;
    /* verilator lint_off UNUSEDSIGNAL */ // status without pins on this board (the fault LED shows the flags; V, B, c drive the decision inside)
    wire [`DECAS_FAULT_CODE_BITS-1:0] fault_code;
    wire [`DECAS_FAULT_CODE_BITS-1:0] gv_fault_code;
    wire          ce;
    wire          activate;
    wire          gv_pending;
    wire [VW-1:0]  feed;
    wire           at_target;
    wire [GBW-1:0] budget;
    wire [NW-1:0]  norm;
    wire          unused_uart_rx = i_uart_rx;
    /* verilator lint_on UNUSEDSIGNAL */

    decas_governed_core #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS), .DATAPATH(DATAPATH)) u_core (
        .i_clk          (i_clk),
        .i_reset        (reset),
        .i_enable       (r_ce_sync[1]),
        .i_feed_hold    (1'b0),
        .i_ld_valid     (r_word_valid & ~r_word_sel),
        .o_ld_ready     (core_ready),
        .i_ld_data      (r_word),
        .i_ld_last      (r_word_last),
        .i_gv_valid     (r_word_valid & r_word_sel),
        .o_gv_ready     (gv_ready),
        .i_gv_data      (r_word),
        .i_gv_last      (r_word_last),
        .i_ahead        ({(M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_STOP_AHEAD_LOG2+1){1'b0}}),  // no stop ahead (STOP_AHEAD = 0)
        .o_tick         (o_tick),
        .o_step         (o_step),
        .o_dir          (o_dir),
        .o_tag          (tag),
        .o_seg_last     (o_seg_last),
        .o_busy         (busy),
        .o_pending      (o_pending),
        .o_fault        (fault),
        .o_fault_code   (fault_code),
        .o_ld_errors    (ld_errors),
        .o_ce           (ce),
        .o_activate     (activate),
        .o_gv_pending   (gv_pending),
        .o_gv_fault     (gv_fault),
        .o_gv_fault_code(gv_fault_code),
        .o_gv_ld_errors (gv_ld_errors),
        .o_feed         (feed),
        .o_at_target    (at_target),
        .o_budget       (budget),
        .o_norm         (norm)
    );

    assign o_ld_ready    = (r_sel_sync[1] ? gv_ready : core_ready) & ~r_word_valid;
    assign o_tag_parity  = ^tag;
    assign o_led_busy_n  = ~busy;
    assign o_led_fault_n = ~(fault | gv_fault | (|ld_errors) | (|gv_ld_errors));
    assign o_uart_tx     = 1'b1;
endmodule

`default_nettype wire
