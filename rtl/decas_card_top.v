// decas_card_top -- board top of the motion card decas_card (docs/card.md, "Card top"; figures
// and commands in docs/synthesis.md, "Card top") for the iCEBreaker (UP5K) and the iCE40-HX8K
// breakout board; pins in constraints/icebreaker_card.pcf and constraints/hx8k_breakout_card.pcf
// (constraints/README.md).
//
//   * clock: the boards' 12 MHz oscillator (i_clk_12mhz) into an iCE40 PLL (PLL = 1:
//     SB_PLL40_PAD, the iCEBreaker's pin 35 is a PLL pad; PLL = 2: SB_PLL40_CORE, the HX8K
//     breakout's J3 is not) whose global output is the card clock, or, PLL = 0, the oscillator
//     itself (simulation, lint, and a card slower than the PLL's 16 MHz minimum output).
//     Card clock = 12 MHz * (DIVF + 1) / ((DIVR + 1) * 2^DIVQ) (SIMPLE feedback), with
//     12 MHz / (DIVR + 1) in 10 .. 133 MHz and the VCO, 12 MHz * (DIVF + 1) / (DIVR + 1), in
//     533 .. 1066 MHz; `icepll -i 12 -o MHZ` prints DIVR, DIVF, DIVQ and FILTER_RANGE.
//   * reset: power-on, synchronous, active high into decas_card: held from configuration until
//     the PLL's LOCK (synchronised) has been high for 2^RESET_HOLD_BITS card clocks, and again
//     whenever LOCK falls. After it the card's e-stop is latched (docs/card.md): the host
//     sends REARM.
//   * pins: SPI mode 0 (SCLK, CS_N, MOSI, MISO) of the host link, step/dir per axis, the drive
//     enable (high while the e-stop is not latched; ENABLE_ACTIVE_LOW inverts it), the e-stop
//     input (ESTOP_ACTIVE_LOW = 0: high is e-stop, for a normally closed contact to GND with
//     the pin's pull-up, so that a pressed button or a broken wire stops; 1: low is e-stop,
//     inverted here for decas_card's active-high i_estop).
//   * LEDs (LED_ACTIVE_LOW: the iCEBreaker's are active low, the HX8K breakout's active high):
//     status: off while the e-stop is latched, blinking (1 to 2 Hz) while STARTED,
//     on while armed and not started; alarm: on while the e-stop pin is active or a fault is
//     latched (the state byte's ESTOP_PIN and FAULT bits).
//
// Parameters:
//   DEGREE, AXES, M_MAX, FRAC_BITS, QUEUE_DEPTH_LOG2, TIMING_BITS, MAX_PAYLOAD, STOP_AHEAD
//                     decas_card's (QUEUE_DEPTH_LOG2 9: 512 entries of 34 bits, five
//                     SB_RAM40_4K; STOP_AHEAD 1 costs about 1400 LCs: the HX8K card fits
//                     only with STOP_AHEAD 0)
//   PLL               0 none, 1 SB_PLL40_PAD, 2 SB_PLL40_CORE
//   DIVR, DIVF, DIVQ, FILTER_RANGE  the PLL's dividers and loop filter (icepll; default
//                     `icepll -i 12 -o 24`: 24 MHz)
//   ESTOP_ACTIVE_LOW, ENABLE_ACTIVE_LOW, LED_ACTIVE_LOW  pin polarities (0 or 1)
// The defaults (M_MAX 20, TIMING_BITS 16, STOP_AHEAD 1) are decas_card's; they fit neither
// board at (3,3): the HX8K takes M_MAX 5 with TIMING_BITS 8 and STOP_AHEAD 0 (docs/synthesis.md,
// "Card top").
`default_nettype none
`include "decas_defs.vh"

module decas_card_top #(
    parameter integer DEGREE            = 3,
    parameter integer AXES              = 3,
    parameter integer M_MAX             = 20,
    parameter integer FRAC_BITS         = 0,
    parameter integer QUEUE_DEPTH_LOG2  = 9,
    parameter integer TIMING_BITS       = 16,
    parameter integer MAX_PAYLOAD       = 255,
    parameter integer STOP_AHEAD        = 1,
    parameter integer PLL               = 1,
    parameter integer DIVR              = 0,
    parameter integer DIVF              = 63,
    parameter integer DIVQ              = 5,
    parameter integer FILTER_RANGE      = 1,
    parameter integer ESTOP_ACTIVE_LOW  = 0,
    parameter integer ENABLE_ACTIVE_LOW = 0,
    parameter integer LED_ACTIVE_LOW    = 1
) (
    input  wire            i_clk_12mhz,   // the board's oscillator
    // host link, SPI mode 0
    input  wire            i_spi_sclk,
    input  wire            i_spi_cs_n,
    input  wire            i_spi_mosi,
    output wire            o_spi_miso,
    // e-stop (polarity ESTOP_ACTIVE_LOW; asynchronous, synchronised in decas_card)
    input  wire            i_estop_pin,
    // drives
    output wire [AXES-1:0] o_step,
    output wire [AXES-1:0] o_dir,
    output wire            o_drive_enable,
    // LEDs (polarity LED_ACTIVE_LOW)
    output wire            o_led_status,
    output wire            o_led_alarm
);
    localparam integer F_IN_KHZ        = 12000;
    localparam integer PFD_KHZ         = F_IN_KHZ / (DIVR + 1);
    localparam integer VCO_KHZ         = PFD_KHZ * (DIVF + 1);
    localparam integer CLOCK_KHZ       = (PLL == 0) ? F_IN_KHZ : VCO_KHZ / (1 << DIVQ);
    localparam integer RESET_HOLD_BITS = 8;                        // 256 clocks after LOCK
    localparam integer BLINK_BITS      = $clog2(CLOCK_KHZ) + 9;    // the LED toggles every 2^(BLINK_BITS-1) clocks
    localparam [7:0]   ST_STARTED       = `DECAS_CARD_STATE_STARTED;
    localparam [7:0]   ST_ESTOP_LATCHED = `DECAS_CARD_STATE_ESTOP_LATCHED;
    localparam [7:0]   ST_ESTOP_PIN     = `DECAS_CARD_STATE_ESTOP_PIN;
    localparam [7:0]   ST_FAULT         = `DECAS_CARD_STATE_FAULT;

    generate
        if (PLL < 0 || PLL > 2) begin : g_bad_pll
            $error("decas_card_top: PLL must be 0 (none), 1 (SB_PLL40_PAD) or 2 (SB_PLL40_CORE)");
            decas_illegal_parameter_card_top_PLL u_illegal ();
        end
        if (DIVR < 0 || DIVR > 15 || DIVF < 0 || DIVF > 127 || DIVQ < 1 || DIVQ > 6
            || FILTER_RANGE < 0 || FILTER_RANGE > 7) begin : g_bad_pll_dividers
            $error("decas_card_top: DIVR 0..15, DIVF 0..127, DIVQ 1..6, FILTER_RANGE 0..7");
            decas_illegal_parameter_card_top_DIV u_illegal ();
        end
        if (PLL != 0 && (PFD_KHZ < 10000 || PFD_KHZ > 133000 || VCO_KHZ < 533000 || VCO_KHZ > 1066000))
        begin : g_bad_pll_range
            $error("decas_card_top: 12 MHz/(DIVR+1) must be 10..133 MHz and the VCO 533..1066 MHz (icepll -i 12 -o MHZ)");
            decas_illegal_parameter_card_top_VCO u_illegal ();
        end
        if (ESTOP_ACTIVE_LOW < 0 || ESTOP_ACTIVE_LOW > 1 || ENABLE_ACTIVE_LOW < 0 || ENABLE_ACTIVE_LOW > 1
            || LED_ACTIVE_LOW < 0 || LED_ACTIVE_LOW > 1) begin : g_bad_polarity
            $error("decas_card_top: ESTOP_ACTIVE_LOW, ENABLE_ACTIVE_LOW and LED_ACTIVE_LOW are 0 or 1");
            decas_illegal_parameter_card_top_polarity u_illegal ();
        end
    endgenerate

    // ---------------------------------------------------------------- clock
    wire clk;
    wire pll_lock;
    generate
        if (PLL == 0) begin : g_no_pll
            assign clk      = i_clk_12mhz;
            assign pll_lock = 1'b1;
        end else begin : g_pll
            localparam [3:0] DIVR_BITS  = DIVR[3:0];
            localparam [6:0] DIVF_BITS  = DIVF[6:0];
            localparam [2:0] DIVQ_BITS  = DIVQ[2:0];
            localparam [2:0] RANGE_BITS = FILTER_RANGE[2:0];
            if (PLL == 1) begin : g_pad
                /* verilator lint_off PINCONNECTEMPTY */ // the core output, the dynamic-delay and shift-register ports are not used
                SB_PLL40_PAD #(
                    .FEEDBACK_PATH("SIMPLE"),
                    .PLLOUT_SELECT("GENCLK"),
                    .DIVR(DIVR_BITS),
                    .DIVF(DIVF_BITS),
                    .DIVQ(DIVQ_BITS),
                    .FILTER_RANGE(RANGE_BITS)
                ) u_pll (
                    .PACKAGEPIN     (i_clk_12mhz),
                    .PLLOUTCORE     (),
                    .PLLOUTGLOBAL   (clk),
                    .EXTFEEDBACK    (1'b0),
                    .DYNAMICDELAY   (8'd0),
                    .LOCK           (pll_lock),
                    .BYPASS         (1'b0),
                    .RESETB         (1'b1),
                    .LATCHINPUTVALUE(1'b0),
                    .SDO            (),
                    .SDI            (1'b0),
                    .SCLK           (1'b0)
                );
                /* verilator lint_on PINCONNECTEMPTY */
            end else begin : g_core
                /* verilator lint_off PINCONNECTEMPTY */ // as above
                SB_PLL40_CORE #(
                    .FEEDBACK_PATH("SIMPLE"),
                    .PLLOUT_SELECT("GENCLK"),
                    .DIVR(DIVR_BITS),
                    .DIVF(DIVF_BITS),
                    .DIVQ(DIVQ_BITS),
                    .FILTER_RANGE(RANGE_BITS)
                ) u_pll (
                    .REFERENCECLK   (i_clk_12mhz),
                    .PLLOUTCORE     (),
                    .PLLOUTGLOBAL   (clk),
                    .EXTFEEDBACK    (1'b0),
                    .DYNAMICDELAY   (8'd0),
                    .LOCK           (pll_lock),
                    .BYPASS         (1'b0),
                    .RESETB         (1'b1),
                    .LATCHINPUTVALUE(1'b0),
                    .SDO            (),
                    .SDI            (1'b0),
                    .SCLK           (1'b0)
                );
                /* verilator lint_on PINCONNECTEMPTY */
            end
        end
    endgenerate

    // ---------------------------------------------------------------- power-on reset
    // Flip-flops start at 0 after configuration (the initial values), so the card is in reset
    // from the first card clock on, before the PLL has locked.
    reg [1:0]                 r_lock_sync  = 2'b00;
    reg [RESET_HOLD_BITS-1:0] r_hold_count = {RESET_HOLD_BITS{1'b0}};
    reg                       r_running    = 1'b0;
    always @(posedge clk) begin
        r_lock_sync <= {r_lock_sync[0], pll_lock};
        if (!r_lock_sync[1])      r_hold_count <= {RESET_HOLD_BITS{1'b0}};
        else if (!(&r_hold_count)) r_hold_count <= r_hold_count + 1'b1;
        r_running <= r_lock_sync[1] & (&r_hold_count);
    end
    wire reset = ~r_running;

    // ---------------------------------------------------------------- the card
    wire [7:0]  state;
    wire        enable;
    /* verilator lint_off UNUSEDSIGNAL */ // reported to the host in READ_STATUS, no pins on these boards
    wire [AXES*32-1:0]       positions;
    wire [QUEUE_DEPTH_LOG2:0] queue_level;
    wire [15:0]               tag;
    /* verilator lint_on UNUSEDSIGNAL */

    decas_card #(
        .DEGREE          (DEGREE),
        .AXES            (AXES),
        .M_MAX           (M_MAX),
        .FRAC_BITS       (FRAC_BITS),
        .QUEUE_DEPTH_LOG2(QUEUE_DEPTH_LOG2),
        .TIMING_BITS     (TIMING_BITS),
        .MAX_PAYLOAD     (MAX_PAYLOAD),
        .STOP_AHEAD      (STOP_AHEAD)
    ) u_card (
        .i_clk        (clk),
        .i_reset      (reset),
        .i_sclk       (i_spi_sclk),
        .i_cs_n       (i_spi_cs_n),
        .i_mosi       (i_spi_mosi),
        .o_miso       (o_spi_miso),
        .i_estop      (i_estop_pin ^ (ESTOP_ACTIVE_LOW != 0)),
        .o_step_pin   (o_step),
        .o_dir_pin    (o_dir),
        .o_enable     (enable),
        .o_state      (state),
        .o_positions  (positions),
        .o_queue_level(queue_level),
        .o_tag        (tag)
    );

    // ---------------------------------------------------------------- drive enable, LEDs
    reg [BLINK_BITS-1:0] r_blink = {BLINK_BITS{1'b0}};
    always @(posedge clk) r_blink <= r_blink + 1'b1;
    wire status_on = ((state & ST_ESTOP_LATCHED) == 8'd0)
                   & (((state & ST_STARTED) == 8'd0) | r_blink[BLINK_BITS-1]);
    wire alarm_on  = (state & (ST_ESTOP_PIN | ST_FAULT)) != 8'd0;

    assign o_drive_enable = enable ^ (ENABLE_ACTIVE_LOW != 0);
    assign o_led_status   = status_on ^ (LED_ACTIVE_LOW != 0);
    assign o_led_alarm    = alarm_on ^ (LED_ACTIVE_LOW != 0);
endmodule

`default_nettype wire
