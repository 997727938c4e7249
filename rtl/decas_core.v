// decas_core -- cascaded-DDA Bezier interpolator core (docs/algorithm.md, docs/rtl.md).
//
// AXES axes, each an exact-mode forward-differencing cascade (MODE = DECAS_MODE_EXACT), a
// paper-mode cascade of DDA integrators (MODE = DECAS_MODE_PAPER) or a rational remainder
// cascade with one shared weight cascade (MODE = DECAS_MODE_RATIONAL, docs/algorithm.md 7: every
// segment, polynomial ones with equal weights), fed by segment images
// (docs/algorithm.md section 6) through a double buffer: the host loads the next image into the
// shadow buffer while the current segment iterates, and the image becomes active on the edge of
// the current segment's last iteration (no idle iteration between segments). One iteration of
// every stage of every axis per clock with i_ce high while a segment is active.
//
// Parameters (illegal values stop elaboration in Yosys and Verilator):
//   DEGREE  1 .. DECAS_MAX_DEGREE (15). Highest segment degree; segments of lower degree (lines
//           included) run on the same core. Also the exact mode's scale degree N.
//   AXES    1 .. DECAS_MAX_AXES (6).
//   M_MAX   1 .. DECAS_CORE_MAX_M (30), default 20. Largest m of a segment (2^m iterations).
//   MODE    DECAS_MODE_EXACT (0, default), DECAS_MODE_PAPER (1) or DECAS_MODE_RATIONAL (2).
//   WEIGHT_BITS 1 .. DECAS_MAX_WEIGHT_BITS (32), default DECAS_DEFAULT_WEIGHT_BITS (31): rational
//           mode takes weights below 2^WEIGHT_BITS (docs/algorithm.md 7.4); ignored in the other
//           modes (but checked, so that a core file cannot carry a meaningless value).
//   FRAC_BITS 0 .. DECAS_MAX_FRACTION_BITS (16), default 0: fraction bits F of the control
//           points (docs/algorithm.md 4.7): the points are integers in units of 2^-F BLU, the
//           binary point of a segment is s = DEGREE*m + F and the velocity rule reads
//           |D_1| <= 2^s. Must be 0 in paper mode (the published method works on whole BLU).
//           FRAC_BITS = 0 is the integer-point core (same widths, same behaviour).
// Derived (docs/algorithm.md 4.5, 4.7; same formulas as decas::CoreConfig in the model):
//   S = DEGREE*M_MAX + FRAC_BITS, X_WIDTH = S+1, DIFF_WIDTH = S+2 (D_1), D_t (t >= 2)
//   exact_diff_width(t) bits (docs/algorithm.md 4.5.1, + FRAC_BITS), paper accumulator M_MAX bits and
//   integrand M_MAX+2 bits in the image (its register: PAPER_INTEGRAND_REG_WIDTH, wider when
//   2*DEGREE >= 2^M_MAX), WORDS_PER_SEGMENT = 1 + AXES*(words of X, D_1 .. D_N) (exact; X and
//   D_t take ceil(W/WB) words, X those of D_1)
//   or 1 + AXES*DEGREE*(DEGREE+1)/2*ceil((M_MAX+2)/WB) (paper), WB = DECAS_LOAD_WORD_BITS (32),
//   or 1 + (AXES+1)*(DEGREE+1)*ceil(WR/WB) (rational: V_0 .. V_N, then T_0 .. T_N per axis,
//   docs/algorithm.md 7.5), with every rational register WR = RATIONAL_WIDTH = S + WEIGHT_BITS + 3.
// Rational mode has no D_1: o_d1 is 0 there (the feed governor does not take rational cores).
`default_nettype none
`include "decas_defs.vh"

module decas_core #(
    parameter integer DEGREE = 3,   // highest segment degree, exact-mode scale degree N (1..15)
    parameter integer AXES   = 3,   // number of axes (1..6)
    parameter integer M_MAX  = 20,  // largest m of a segment (1..30)
    parameter integer MODE   = 0,   // `DECAS_MODE_EXACT (0), `DECAS_MODE_PAPER (1) or `DECAS_MODE_RATIONAL (2)
    parameter integer FRAC_BITS = 0, // fraction bits F of the control points (0..16; 0 in paper mode)
    parameter integer WEIGHT_BITS = `DECAS_DEFAULT_WEIGHT_BITS, // rational mode: weights below 2^WEIGHT_BITS (1..32)
    parameter integer FAST_VEL_CHECK = 1  // exact mode: 1 the halt's velocity term registered (faster, about 5 x (S+3) LCs more per axis), 0 combinational (the other modes ignore it)
) (
    input  wire              i_clk,
    input  wire              i_reset,      // synchronous, active high: clears everything
    input  wire              i_ld_valid,   // segment image word stream (docs/algorithm.md section 6)
    output wire              o_ld_ready,   // high while the shadow buffer can take words (= no complete image pending)
    input  wire [`DECAS_LOAD_WORD_BITS-1:0] i_ld_data,  // one word of the image
    input  wire              i_ld_last,    // with i_ld_data: the last word of its image (framing)
    input  wire              i_ce,         // one iteration per clock with i_ce high, while a segment is active
    output reg               o_tick,       // registered: an iteration was performed at the last clock edge
    output reg  [AXES-1:0]   o_step,       // registered, with o_tick: axis stepped in that iteration (0 when o_tick is 0)
    output reg  [AXES-1:0]   o_dir,        // registered: 1 = negative direction; 0 whenever the axis did not step
    output reg  [`DECAS_HDR_TAG_BITS-1:0] o_tag,  // registered: tag (header field DECAS_HDR_TAG_*) of the segment that iteration belonged to
    output reg               o_seg_last,   // registered, with o_tick: that iteration was its segment's last
    output wire              o_busy,       // a segment is active (iterating on i_ce)
    output wire              o_pending,    // a complete next image waits in the shadow buffer
    output reg               o_fault,      // sticky: a fault stopped the core (o_fault_code says why); cleared only by i_reset
    output reg  [`DECAS_FAULT_CODE_BITS-1:0] o_fault_code, // DECAS_FAULT_*: paper overflow, bad m, bad degree, velocity
    output reg  [`DECAS_LD_ERROR_COUNT_BITS-1:0] o_ld_errors, // rejected load frames (saturating); cleared only by i_reset
    // For the feed governor (docs/governor.md), combinational from registers except o_activate:
    output wire              o_activate,   // a pending image becomes active at this edge (depends on i_ce)
    output wire [AXES*(DEGREE*M_MAX+FRAC_BITS+2)-1:0] o_d1,  // exact mode: D_1 of axis a at [a*DIFF_WIDTH +: DIFF_WIDTH]; 0 in paper and rational mode
    output wire [M_MAX:0]    o_m_onehot    // bit m of the active (or last) segment set; 0 after reset
);
    // ---------------------------------------------------------------- derived sizes
    localparam integer WB = `DECAS_LOAD_WORD_BITS;
    localparam integer TB = `DECAS_HDR_TAG_BITS;
    localparam integer IB = 32;                                 // width of a Verilog integer (genvar comparisons)
    localparam integer S = DEGREE * M_MAX + FRAC_BITS;          // largest binary point s
    localparam integer X_WIDTH /*verilator public*/ = S + 1;    // X register
    localparam integer DIFF_WIDTH /*verilator public*/ = S + 2; // D_1 register
    localparam integer PAPER_ACC_WIDTH /*verilator public*/ = M_MAX;        // accumulator
    localparam integer PAPER_INTEGRAND_WIDTH /*verilator public*/ = M_MAX + 2;  // integrand (image)
    // Integrand register: wide enough that an update of a checked value, |Y| <= 2^M_MAX plus a
    // correction of at most 2*DEGREE, cannot wrap before the overflow check sees it.
    localparam integer PAPER_INTEGRAND_REG_BOUND = (1 << M_MAX) + 2 * DEGREE;  // M_MAX <= 30
    localparam integer PAPER_INTEGRAND_REG_WIDTH /*verilator public*/ =
        ($clog2(PAPER_INTEGRAND_REG_BOUND + 1) + 1 > M_MAX + 2) ? $clog2(PAPER_INTEGRAND_REG_BOUND + 1) + 1
                                                                : M_MAX + 2;
    localparam integer INTEGRATORS_PER_AXIS /*verilator public*/ = DEGREE * (DEGREE + 1) / 2;
    // The exact-mode widths W_t of D_t (docs/algorithm.md 4.5.1): EXACT_DIFF_WIDTHS, W_t at
    // [16*(t-1) +: 16]. One definition for this core and decas_serial_core.
`include "decas_exact_widths.vh"
    function integer exact_width;  // t = reg_index, 1 .. DEGREE
        input integer reg_index;
        begin
            exact_width = {16'd0, EXACT_DIFF_WIDTHS[16*(reg_index-1) +: 16]};
        end
    endfunction
    // Image words of exact register t (t = 0 is X, which takes the words of D_1), and where the
    // register starts within an axis's part of the image.
    function integer exact_reg_words;  // t = reg_index
        input integer reg_index;
        begin
            exact_reg_words = (exact_width(reg_index == 0 ? 1 : reg_index) + WB - 1) / WB;
        end
    endfunction
    function integer exact_reg_word_offset;  // t = reg_index
        input integer reg_index;
        integer k;
        begin
            exact_reg_word_offset = 0;
            for (k = 0; k < reg_index; k = k + 1) exact_reg_word_offset = exact_reg_word_offset + exact_reg_words(k);
        end
    endfunction
    // Where D_t starts in an axis's i_init (X first, then D_1 .. D_N at their widths).
    function integer exact_init_lsb;  // t = reg_index
        input integer reg_index;
        integer k;
        begin
            exact_init_lsb = X_WIDTH;
            for (k = 1; k < reg_index; k = k + 1) exact_init_lsb = exact_init_lsb + exact_width(k);
        end
    endfunction
    localparam integer EXACT_WORDS_PER_AXIS = exact_reg_word_offset(DEGREE + 1);
    localparam integer EXACT_INIT_WIDTH = exact_init_lsb(DEGREE + 1);
    localparam integer WORDS_PER_INTEGRAND = (PAPER_INTEGRAND_WIDTH + WB - 1) / WB;
    // Rational mode (docs/algorithm.md 7.4, 7.5): every T_t and V_t register RATIONAL_WIDTH bits.
    localparam integer RATIONAL_WIDTH /*verilator public*/ = S + WEIGHT_BITS + 3;
    localparam integer RATIONAL_REG_WORDS = (RATIONAL_WIDTH + WB - 1) / WB;
    localparam integer RATIONAL_REGS = (AXES + 1) * (DEGREE + 1);   // V_0 .. V_N, T_0 .. T_N per axis
    localparam integer WORDS_PER_SEGMENT /*verilator public*/ =
        (MODE == `DECAS_MODE_PAPER)    ? 1 + AXES * INTEGRATORS_PER_AXIS * WORDS_PER_INTEGRAND :
        (MODE == `DECAS_MODE_RATIONAL) ? 1 + RATIONAL_REGS * RATIONAL_REG_WORDS
                                       : 1 + AXES * EXACT_WORDS_PER_AXIS;

    // ---------------------------------------------------------------- parameter checks
    generate
`include "decas_core_checks.vh"
        if (MODE != `DECAS_MODE_EXACT && MODE != `DECAS_MODE_PAPER && MODE != `DECAS_MODE_RATIONAL) begin : g_bad_mode
            $error("decas_core: MODE must be DECAS_MODE_EXACT, DECAS_MODE_PAPER or DECAS_MODE_RATIONAL");
            decas_illegal_parameter_MODE u_illegal ();
        end
        if (FAST_VEL_CHECK != 0 && FAST_VEL_CHECK != 1) begin : g_bad_fast_vel_check
            $error("decas_core: FAST_VEL_CHECK must be 0 or 1");
            decas_illegal_parameter_FAST_VEL_CHECK u_illegal ();
        end
        if (WEIGHT_BITS < 1 || WEIGHT_BITS > `DECAS_MAX_WEIGHT_BITS) begin : g_bad_weight_bits
            $error("decas_core: WEIGHT_BITS must be 1 .. DECAS_MAX_WEIGHT_BITS");
            decas_illegal_parameter_WEIGHT_BITS u_illegal ();
        end
        if (MODE == `DECAS_MODE_PAPER && FRAC_BITS != 0) begin : g_bad_frac_bits_paper
            $error("decas_core: FRAC_BITS must be 0 in paper mode");
            decas_illegal_parameter_FRAC_BITS_paper u_illegal ();
        end
        // Consistency of rtl/decas_defs.vh: the header fields lie inside one load word.
        if (`DECAS_HDR_M_LSB + `DECAS_HDR_M_BITS > WB || `DECAS_HDR_DEGREE_LSB + `DECAS_HDR_DEGREE_BITS > WB
            || `DECAS_HDR_TAG_LSB + `DECAS_HDR_TAG_BITS > WB) begin : g_bad_header_layout
            $error("decas_core: header fields of decas_defs.vh do not fit in DECAS_LOAD_WORD_BITS");
            decas_illegal_header_layout u_illegal ();
        end
    endgenerate

    // ---------------------------------------------------------------- shadow buffer
`ifdef FORMAL
    wire [$clog2(WORDS_PER_SEGMENT)-1:0] f_ld_count;  // words of the image being loaded (formal)
    wire                                 f_ld_skip;   // the rest of a rejected frame is skipped (formal)
`endif
    wire                       activate;
    wire                       pending;
    wire                       ld_error;   // a load frame was rejected at the last edge
    wire                       ld_shift;   // the shadow image moves down one word at this edge
    /* verilator lint_off UNUSEDSIGNAL */ // header spare bits and the words' bits above each register width are ignored
    wire [WB*WORDS_PER_SEGMENT-1:0] image;
    /* verilator lint_on UNUSEDSIGNAL */

    decas_load_buffer #(.WORDS(WORDS_PER_SEGMENT), .WORD_BITS(WB)) u_load (
        .i_clk    (i_clk),
        .i_reset  (i_reset),
        .i_valid  (i_ld_valid),
        .o_ready  (o_ld_ready),
        .i_data   (i_ld_data),
        .i_last   (i_ld_last),
        .i_take   (activate),
        .o_pending(pending),
        .o_image  (image),
        .o_error  (ld_error),
        .o_shift  (ld_shift)
`ifdef FORMAL
        ,
        .f_count  (f_ld_count),
        .f_skip   (f_ld_skip)
`endif
    );
    assign o_pending = pending;

    wire [`DECAS_HDR_M_BITS-1:0]      hdr_m   = image[`DECAS_HDR_M_LSB +: `DECAS_HDR_M_BITS];
    wire [`DECAS_HDR_DEGREE_BITS-1:0] hdr_deg = image[`DECAS_HDR_DEGREE_LSB +: `DECAS_HDR_DEGREE_BITS];
    wire [`DECAS_HDR_TAG_BITS-1:0]    hdr_tag = image[`DECAS_HDR_TAG_LSB +: `DECAS_HDR_TAG_BITS];

    // The header fields widened to integer width, to compare them with integer constants.
    wire [IB-1:0] hdr_m32   = {{(IB-`DECAS_HDR_M_BITS){1'b0}}, hdr_m};
    wire [IB-1:0] hdr_deg32 = {{(IB-`DECAS_HDR_DEGREE_BITS){1'b0}}, hdr_deg};

    // Per-segment constants decoded from the pending header (compare with constants: no shifter).
    wire [M_MAX:0]   new_m_onehot;  // bit m
    wire [M_MAX:0]   new_cnt;       // 2^m - 2: the iteration counter's start
    wire [M_MAX+1:0] new_mask;      // 2^m - 1
    wire [PAPER_ACC_WIDTH-1:0] new_half;      // 2^(m-1): paper accumulators' start
    wire [DEGREE:1]  new_deg_onehot;
    wire [DEGREE:1]  new_deg_therm;
    genvar i;
    generate
        for (i = 0; i <= M_MAX + 1; i = i + 1) begin : g_mdec
            if (i <= M_MAX) begin : g_onehot
                assign new_m_onehot[i] = (hdr_m32 == i);
                assign new_cnt[i]      = (i >= 1) && (hdr_m32 > i);
            end
            if (i < M_MAX) begin : g_half
                assign new_half[i] = (hdr_m32 == i + 1);
            end
            assign new_mask[i] = (hdr_m32 > i);
        end
        for (i = 1; i <= DEGREE; i = i + 1) begin : g_ddec
            assign new_deg_onehot[i] = (hdr_deg32 == i);
            assign new_deg_therm[i]  = (hdr_deg32 >= i);
        end
    endgenerate

    // ---------------------------------------------------------------- control
    reg              r_active;
    reg  [M_MAX:0]   r_cnt;         // 2^m - 2 - j at iteration j: negative (msb) at the last
    reg  [M_MAX:0]   r_m_onehot;
    reg  [M_MAX+1:0] r_mask;
    reg  [DEGREE:1]  r_deg_onehot;
    reg  [DEGREE:1]  r_deg_therm;
    reg  [TB-1:0]    r_tag;

    // A fault stops the core: no iteration and no activation from the clock it is known (the
    // paper overflow check is registered in the axes, so `over` already stops the next one).
    wire [AXES-1:0] over;
    wire            vel_bad;    // exact mode: an axis's D_1 breaks the velocity rule
    wire            rat_bad;    // rational mode: an axis fails the fault test of docs/algorithm.md 7.4
    wire [AXES-1:0] rat_axis_fault;  // rational mode: the axes' fault tests (0 in the other modes)
    // Checked while a segment is active, before each iteration (as the velocity check): the
    // iteration that would need a second step is not performed.
    assign rat_bad = r_active & (|rat_axis_fault);
    wire halted  = o_fault | (|over) | vel_bad | rat_bad;
    wire last    = r_cnt[M_MAX];
    wire iterate = r_active & i_ce & ~halted;
    assign activate = pending & (~r_active | (iterate & last)) & ~halted;
    assign o_busy   = r_active;
    assign o_activate = activate;
    assign o_m_onehot = r_m_onehot;
    localparam integer FB = `DECAS_FAULT_CODE_BITS;
    localparam [31:0] FAULT_NONE_32  = `DECAS_FAULT_NONE;
    localparam [31:0] FAULT_PAPER_32 = `DECAS_FAULT_PAPER_OVERFLOW;
    localparam [31:0] FAULT_M_32     = `DECAS_FAULT_BAD_M;
    localparam [31:0] FAULT_DEG_32   = `DECAS_FAULT_BAD_DEGREE;
    localparam [31:0] FAULT_VEL_32   = `DECAS_FAULT_VELOCITY;
    localparam [31:0] FAULT_RAT_32   = `DECAS_FAULT_RATIONAL;
    localparam [FB-1:0] FAULT_NONE  = FAULT_NONE_32[FB-1:0];
    localparam [FB-1:0] FAULT_PAPER = FAULT_PAPER_32[FB-1:0];
    localparam [FB-1:0] FAULT_M     = FAULT_M_32[FB-1:0];
    localparam [FB-1:0] FAULT_DEG   = FAULT_DEG_32[FB-1:0];
    localparam [FB-1:0] FAULT_VEL   = FAULT_VEL_32[FB-1:0];
    localparam [FB-1:0] FAULT_RAT   = FAULT_RAT_32[FB-1:0];
    // Header rules checked at activation: a bad image is taken but not run.
    wire bad_m   = (hdr_m32 < `DECAS_MIN_M) || (hdr_m32 > M_MAX);
    wire bad_deg = (hdr_deg32 < 1) || (hdr_deg32 > DEGREE);
    wire bad_hdr = bad_m | bad_deg;

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_active     <= 1'b0;
            r_cnt        <= {(M_MAX+1){1'b0}};
            r_m_onehot   <= {(M_MAX+1){1'b0}};
            r_mask       <= {(M_MAX+2){1'b0}};
            r_deg_onehot <= {DEGREE{1'b0}};
            r_deg_therm  <= {DEGREE{1'b0}};
            r_tag        <= {TB{1'b0}};
        end else if (activate) begin
            r_active     <= ~bad_hdr;
            r_cnt        <= new_cnt;
            r_m_onehot   <= new_m_onehot;
            r_mask       <= new_mask;
            r_deg_onehot <= new_deg_onehot;
            r_deg_therm  <= new_deg_therm;
            r_tag        <= hdr_tag;
        end else if (iterate) begin
            r_cnt <= r_cnt - 1'b1;
            if (last) r_active <= 1'b0;
        end
    end

    // ---------------------------------------------------------------- axes
    // Rational mode: V_0 .. V_N, then T_0 .. T_N of every axis, RATIONAL_WIDTH bits each, as
    // held (read by the lockstep, tests/lockstep; 1 bit, 0, in the other modes).
    localparam integer RATIONAL_STATE_WIDTH = (MODE == `DECAS_MODE_RATIONAL) ? RATIONAL_REGS * RATIONAL_WIDTH : 1;
    /* verilator lint_off UNUSEDSIGNAL */ // observed by the testbench only
    wire [RATIONAL_STATE_WIDTH-1:0] rational_state /*verilator public_flat_rd*/;
    /* verilator lint_on UNUSEDSIGNAL */
    wire [AXES-1:0] step;
    wire [AXES-1:0] dir;
    genvar a, t;
    generate
        if (MODE == `DECAS_MODE_PAPER) begin : g_paper
            localparam integer YW = PAPER_INTEGRAND_WIDTH;
            localparam integer NI = INTEGRATORS_PER_AXIS;
            for (a = 0; a < AXES; a = a + 1) begin : g_axis
                wire [NI*YW-1:0] y_init;
                for (t = 0; t < NI; t = t + 1) begin : g_item
                    assign y_init[t*YW +: YW] = image[WB * (1 + (a*NI + t) * WORDS_PER_INTEGRAND) +: YW];
                end
                decas_paper_axis #(.N(DEGREE), .M_MAX(M_MAX), .YRW(PAPER_INTEGRAND_REG_WIDTH)) u_axis (
                    .i_clk       (i_clk),
                    .i_reset     (i_reset),
                    .i_load      (activate),
                    .i_iter      (iterate),
                    .i_y_init    (y_init),
                    .i_a_init    (new_half),
                    .i_m_onehot  (r_m_onehot),
                    .i_mask      (r_mask),
                    .i_deg_onehot(r_deg_onehot),
                    .i_deg_therm (r_deg_therm),
                    .o_step      (step[a]),
                    .o_dir       (dir[a]),
                    .o_over      (over[a])
                );
            end
            assign vel_bad = 1'b0;  // paper mode has its own check (the integrand overflow)
            assign rat_axis_fault = {AXES{1'b0}};
            assign o_d1 = {(AXES*DIFF_WIDTH){1'b0}};  // no D_1 registers in paper mode
            assign rational_state = 1'b0;
            /* verilator lint_off UNUSEDSIGNAL */ // the shift serves the exact mode's registered decodes
            wire unused_shift = ld_shift;
            /* verilator lint_on UNUSEDSIGNAL */
        end
        // Separate ifs, not an else-if chain: Yosys names a block of an else-if chain one level
        // deeper, and the formal properties below name g_exact.* by its path.
        if (MODE == `DECAS_MODE_RATIONAL) begin : g_rational
            // docs/algorithm.md 7: the shared V cascade and one remainder cascade per axis.
            // Register k of the image (k = 0 .. N: V_k; then T_t of axis a at k = (a+1)(N+1) + t)
            // starts at word 1 + k*RATIONAL_REG_WORDS; the core keeps its low RATIONAL_WIDTH bits.
            localparam integer WR = RATIONAL_WIDTH;
            localparam integer NR = DEGREE + 1;     // registers per cascade
            wire [NR*WR-1:0] v_init;
            wire [NR*WR-1:0] v_held;
            wire [NR*WR-1:0] v_next;
            for (t = 0; t < NR; t = t + 1) begin : g_v_init
                assign v_init[t*WR +: WR] = image[WB * (1 + t * RATIONAL_REG_WORDS) +: WR];
            end
            decas_rational_weight #(.N(DEGREE), .WR(WR)) u_weight (
                .i_clk   (i_clk),
                .i_reset (i_reset),
                .i_load  (activate),
                .i_iter  (iterate),
                .i_init  (v_init),
                .o_v     (v_held),
                .o_v_next(v_next)
            );
            assign rational_state[0 +: NR*WR] = v_held;
            for (a = 0; a < AXES; a = a + 1) begin : g_axis
                wire [NR*WR-1:0] t_init;
                wire [NR*WR-1:0] t_held;
                for (t = 0; t < NR; t = t + 1) begin : g_t_init
                    assign t_init[t*WR +: WR] = image[WB * (1 + ((a + 1) * NR + t) * RATIONAL_REG_WORDS) +: WR];
                end
                decas_rational_axis #(.N(DEGREE), .WR(WR)) u_axis (
                    .i_clk   (i_clk),
                    .i_reset (i_reset),
                    .i_load  (activate),
                    .i_iter  (iterate),
                    .i_init  (t_init),
                    .i_v_next(v_next),
                    .o_step  (step[a]),
                    .o_dir   (dir[a]),
                    .o_fault (rat_axis_fault[a]),
                    .o_t     (t_held)
                );
                assign rational_state[(a + 1) * NR * WR +: NR * WR] = t_held;
                assign over[a] = 1'b0;
            end
            assign vel_bad = 1'b0;
            assign o_d1 = {(AXES*DIFF_WIDTH){1'b0}};  // no D_1 registers in rational mode
            /* verilator lint_off UNUSEDSIGNAL */ // the decodes of the other modes
            wire unused_other = &{1'b0, r_mask, new_half, r_deg_onehot, r_deg_therm, ld_shift};
            /* verilator lint_on UNUSEDSIGNAL */
        end
        if (MODE == `DECAS_MODE_EXACT) begin : g_exact
            // Per-segment constants of the velocity check (s = DEGREE*m + FRAC_BITS), decoded
            // from the header like the one-hot m: bit i of the mask is set for i >= s, the unit
            // is 2^s (0 for an m above M_MAX).
            function [DIFF_WIDTH-1:0] unit_of;
                input [IB-1:0] m32;
                integer k;
                begin
                    unit_of = {DIFF_WIDTH{1'b0}};
                    for (k = FRAC_BITS; k < DIFF_WIDTH; k = k + 1)
                        if ((k - FRAC_BITS) % DEGREE == 0 && m32 == (k - FRAC_BITS) / DEGREE) unit_of[k] = 1'b1;
                end
            endfunction
            function [DIFF_WIDTH-2:0] hi_mask_of;
                input [IB-1:0] m32;
                integer k;
                begin
                    hi_mask_of = {(DIFF_WIDTH-1){1'b0}};
                    for (k = FRAC_BITS; k < DIFF_WIDTH - 1; k = k + 1)   // bits below FRAC_BITS: 0 (s >= FRAC_BITS + DEGREE)
                        if (m32 <= (k - FRAC_BITS) / DEGREE) hi_mask_of[k] = 1'b1;
                end
            endfunction
            reg  [DIFF_WIDTH-2:0] r_hi_mask;
            reg  [DIFF_WIDTH-1:0] r_unit;
            wire [DIFF_WIDTH-2:0] new_hi_mask = hi_mask_of(hdr_m32);
            wire [DIFF_WIDTH-1:0] new_unit;     // the pending header's unit
            wire [DIFF_WIDTH-1:0] new_unit_n;   // and its complement
            wire [AXES-1:0] axis_vel_bad;
            wire [AXES-1:0] axis_vel_bad_ld;
            wire [AXES-1:0] axis_vel_bad_it;
            if (FAST_VEL_CHECK == 1) begin : g_vel_fast
                // The load's constants are registers, kept with the header word 1 of the shadow
                // buffer holds (word 0 after the next shift; zeros at a reset, as the buffer's):
                // the load's check needs no decode after the header's registers.
                wire [IB-1:0] next_m32 = i_reset ? {IB{1'b0}}
                                       : {{(IB-`DECAS_HDR_M_BITS){1'b0}}, image[WB + `DECAS_HDR_M_LSB +: `DECAS_HDR_M_BITS]};
                reg [DIFF_WIDTH-1:0] r_ld_unit, r_ld_unit_n;
                always @(posedge i_clk) begin
                    if (i_reset | ld_shift) begin
                        r_ld_unit   <= unit_of(next_m32);
                        r_ld_unit_n <= ~unit_of(next_m32);
                    end
                end
                assign new_unit   = r_ld_unit;
                assign new_unit_n = r_ld_unit_n;
                // The halt's velocity term is a register per axis: the check an axis would have
                // after the edge, taken at each load and iteration (0 after a segment's last
                // iteration: the term is that of the active segment). So the halt, and the
                // enable of every register behind it, wait for no adder.
                reg [AXES-1:0] r_vel_halt;
                always @(posedge i_clk) begin
                    if (i_reset) r_vel_halt <= {AXES{1'b0}};
                    else if (activate) r_vel_halt <= axis_vel_bad_ld;
                    else if (iterate) r_vel_halt <= axis_vel_bad_it & {AXES{~last}};
                end
                assign vel_bad = |r_vel_halt;
`ifdef FORMAL
                // the registered decodes are those of the pending header; the halt's term is the
                // combinational one of the checks as held (docs/formal.md)
                reg f_fast_past = 1'b0;
                always @(posedge i_clk) f_fast_past <= 1'b1;
                always @(*) if (f_fast_past) begin
                    assert(r_ld_unit == unit_of(hdr_m32) && r_ld_unit_n == ~r_ld_unit);
                    assert(o_fault || r_vel_halt == (axis_vel_bad & {AXES{r_active}}));
                end
`endif
                /* verilator lint_off UNUSEDSIGNAL */ // the check as held: the formal properties read it
                wire unused_held = &{1'b0, axis_vel_bad};
                /* verilator lint_on UNUSEDSIGNAL */
            end else begin : g_vel_comb
                assign new_unit   = unit_of(hdr_m32);
                assign new_unit_n = ~new_unit;
                // Checked while a segment is active, before each iteration: the iteration that
                // would lose steps is not performed (halted), and the fault says why.
                assign vel_bad = r_active & (|axis_vel_bad);
                /* verilator lint_off UNUSEDSIGNAL */ // the fast form's checks and the shift
                wire unused_fast = &{1'b0, axis_vel_bad_ld, axis_vel_bad_it, ld_shift};
                /* verilator lint_on UNUSEDSIGNAL */
            end
            always @(posedge i_clk) begin
                if (i_reset) begin
                    r_hi_mask <= {(DIFF_WIDTH-1){1'b0}};
                    r_unit    <= {DIFF_WIDTH{1'b0}};
                end else if (activate) begin
                    r_hi_mask <= new_hi_mask;
                    r_unit    <= new_unit;
                end
            end
            for (a = 0; a < AXES; a = a + 1) begin : g_axis
                wire [EXACT_INIT_WIDTH-1:0] init;
                assign init[X_WIDTH-1:0] = image[WB * (1 + a * EXACT_WORDS_PER_AXIS) +: X_WIDTH];
                for (t = 1; t <= DEGREE; t = t + 1) begin : g_reg
                    // localparams, so that the layout is computed at elaboration (Verilator
                    // evaluates a function call in a part-select every clock)
                    localparam integer INIT_LSB = exact_init_lsb(t);
                    localparam integer WIDTH = exact_width(t);
                    localparam integer IMAGE_LSB = WB * (1 + a * EXACT_WORDS_PER_AXIS + exact_reg_word_offset(t));
                    assign init[INIT_LSB +: WIDTH] = image[IMAGE_LSB +: WIDTH];
                end
                decas_exact_axis #(.N(DEGREE), .M_MAX(M_MAX), .F(FRAC_BITS), .XW(X_WIDTH), .DW(DIFF_WIDTH),
                                   .DWS(EXACT_DIFF_WIDTHS), .IW(EXACT_INIT_WIDTH), .FAST_VEL_CHECK(FAST_VEL_CHECK)) u_axis (
                    .i_clk     (i_clk),
                    .i_reset   (i_reset),
                    .i_load    (activate),
                    .i_iter    (iterate),
                    .i_init    (init),
                    .i_m_onehot(r_m_onehot),
                    .i_hi_mask (r_hi_mask),
                    .i_unit    (r_unit),
                    .i_ld_unit (new_unit),
                    .i_ld_unit_n(new_unit_n),
                    .o_step    (step[a]),
                    .o_dir     (dir[a]),
                    .o_vel_bad (axis_vel_bad[a]),
                    .o_vel_bad_ld(axis_vel_bad_ld[a]),
                    .o_vel_bad_it(axis_vel_bad_it[a]),
                    .o_d1      (o_d1[a*DIFF_WIDTH +: DIFF_WIDTH])
                );
                assign over[a] = 1'b0;
            end
            assign rat_axis_fault = {AXES{1'b0}};
            assign rational_state = 1'b0;
            // The paper mode's per-segment decodes are not used in exact mode.
            /* verilator lint_off UNUSEDSIGNAL */ // mask, accumulator start and degree decodes: paper mode only
            wire unused_paper = &{1'b0, r_mask, new_half, r_deg_onehot, r_deg_therm};
            /* verilator lint_on UNUSEDSIGNAL */
        end
    endgenerate

    // ---------------------------------------------------------------- outputs
    always @(posedge i_clk) begin
        if (i_reset) begin
            o_tick     <= 1'b0;
            o_step     <= {AXES{1'b0}};
            o_dir      <= {AXES{1'b0}};
            o_tag      <= {TB{1'b0}};
            o_seg_last <= 1'b0;
            o_fault    <= 1'b0;
            o_fault_code <= FAULT_NONE;
            o_ld_errors  <= {`DECAS_LD_ERROR_COUNT_BITS{1'b0}};
        end else begin
            if (ld_error && ~&o_ld_errors) o_ld_errors <= o_ld_errors + 1'b1;
            o_tick     <= iterate;
            o_step     <= iterate ? step : {AXES{1'b0}};
            o_dir      <= iterate ? (dir & step) : {AXES{1'b0}};
            o_seg_last <= iterate & last;
            if (iterate) o_tag <= r_tag;
            // over is registered in the axes: the fault rises one clock after the o_tick of the
            // iteration that overflowed.
            if (!o_fault) begin
                if (|over) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_PAPER;
                end else if (activate & bad_m) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_M;
                end else if (activate & bad_deg) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_DEG;
                end else if (vel_bad) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_VEL;
                end else if (rat_bad) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_RAT;
                end
            end
        end
    end

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md). DECAS_FORMAL_CORE: decas_core is the top under test;
    // the input assumptions (reset first, legal headers) hold only then, and so do the
    // properties that need them. The submodules' input assumptions are asserts here.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;

    // A header the core supports (docs/rtl.md): 1 <= m <= M_MAX, 1 <= d <= DEGREE.
    function f_legal_header;
        input [WB-1:0] w;
        reg [IB-1:0] fm, fd;
        begin
            fm = {{(IB-`DECAS_HDR_M_BITS){1'b0}}, w[`DECAS_HDR_M_LSB +: `DECAS_HDR_M_BITS]};
            fd = {{(IB-`DECAS_HDR_DEGREE_BITS){1'b0}}, w[`DECAS_HDR_DEGREE_LSB +: `DECAS_HDR_DEGREE_BITS]};
            f_legal_header = fm >= 1 && fm <= M_MAX && fd >= 1 && fd <= DEGREE;
        end
    endfunction

    localparam integer F_CW = $clog2(WORDS_PER_SEGMENT);
    wire f_ld_accept = i_ld_valid && o_ld_ready;

`ifdef DECAS_FORMAL_CORE
    always @(*) if (!f_past_valid) assume(i_reset);
    // The host sends supported headers (the word accepted at position 0 of an image).
    always @(*) if (f_ld_accept && f_ld_count == {F_CW{1'b0}}) assume(f_legal_header(i_ld_data));
`endif

    // ---- outputs (any image, any m): hold for every header
    always @(*) if (f_past_valid) begin
        assert((o_dir & ~o_step) == {AXES{1'b0}});   // o_dir only with the matching o_step
        if (!o_tick) assert(o_step == {AXES{1'b0}}); // no step without a tick
        if (o_seg_last) assert(o_tick);              // o_seg_last only with o_tick
        // the fault code says why exactly when there is a fault; exact mode knows one reason
        // besides the header rules (the velocity check), paper mode one more (the overflow)
        assert(o_fault == (o_fault_code != FAULT_NONE));
        if (MODE == `DECAS_MODE_EXACT) assert(o_fault_code != FAULT_PAPER && o_fault_code != FAULT_RAT);
        if (MODE == `DECAS_MODE_PAPER) assert(o_fault_code != FAULT_VEL && o_fault_code != FAULT_RAT);
        if (MODE == `DECAS_MODE_RATIONAL) assert(o_fault_code != FAULT_PAPER && o_fault_code != FAULT_VEL);
        assert(o_busy == r_active);
        assert(!activate || pending);
        if (activate && r_active) assert(iterate && last);  // activation while busy: last edge only
        // the one-hot decodes are never more than one-hot (whatever the header)
        assert($onehot0(r_m_onehot));
        assert($onehot0(r_deg_onehot));
    end
    always @(posedge i_clk) if (f_past_valid) begin
        if ($past(i_reset)) begin
            assert(!o_tick && o_step == {AXES{1'b0}} && !o_seg_last && !o_fault && !r_active);
        end else begin
            assert(o_tick == $past(iterate));
            assert(o_seg_last == $past(iterate && last));
            if ($past(iterate)) assert(o_tag == $past(r_tag));
            else                assert(o_tag == $past(o_tag));
            // a segment ends only at its last iteration, and then unless the next is pending
            if ($past(r_active) && !r_active) assert($past(iterate && last && !pending));
            if ($past(iterate && last && !pending)) assert(!r_active);
            if ($past(o_fault)) assert(o_fault);   // sticky
        end
    end

    // ---- segment control, with legal headers
    // f_iter: iterations (i_ce edges) of the active segment since its activation.
    reg [M_MAX:0]                    f_iter;
    reg [`DECAS_HDR_M_BITS-1:0]      f_m;
    reg [`DECAS_HDR_DEGREE_BITS-1:0] f_d;
    always @(posedge i_clk) begin
        if (i_reset) f_iter <= {(M_MAX+1){1'b0}};
        else if (activate) begin
            f_iter <= {(M_MAX+1){1'b0}};
            f_m    <= hdr_m;
            f_d    <= hdr_deg;
        end else if (iterate) f_iter <= f_iter + 1'b1;
    end
    wire [M_MAX+1:0] f_len = {{(M_MAX+1){1'b0}}, 1'b1} << f_m;  // 2^m iterations per segment
    wire [M_MAX+1:0] f_iter_w = {1'b0, f_iter};
    wire [M_MAX+1:0] f_cnt_w = f_len - 2'd2 - f_iter_w;          // expected counter value
    wire [DEGREE:0]  f_d_pow = {{DEGREE{1'b0}}, 1'b1} << f_d;      // 2^d

`ifdef DECAS_FORMAL_CORE
    always @(*) if (f_past_valid) begin
        // the image being loaded or pending starts with a legal header
        if (pending) assert(f_legal_header(image[0 +: WB]));
        else if (f_ld_count != {F_CW{1'b0}})
            assert(f_legal_header(image[WB * (WORDS_PER_SEGMENT - f_ld_count) +: WB]));
        if (r_active) begin
            assert(f_m >= 1 && f_m <= M_MAX);
            assert(f_d >= 1 && f_d <= DEGREE);
            // one-hot registers are one-hot: bit m, bit d; the mask and thermometer agree
            assert(r_m_onehot == f_len[M_MAX:0]);
            assert(r_mask == f_len - 1'b1);
            assert(r_deg_onehot == f_d_pow[DEGREE:1]);
            assert(r_deg_therm == f_d_pow[DEGREE-1:0] - 1'b1);
            // the down counter holds 2^m - 2 - (iterations so far)
            assert(f_iter_w < f_len);
            assert(r_cnt == f_cnt_w[M_MAX:0]);
            // the last iteration is exactly the 2^m-th of the segment
            assert(last == (f_iter_w == f_len - 1'b1));
        end
    end
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        // o_seg_last comes with the 2^m-th iteration after the activation, never another one
        if (o_seg_last) assert($past(f_iter_w) == $past(f_len) - 1'b1);
        if ($past(iterate) && $past(f_iter_w) == $past(f_len) - 1'b1) assert(o_seg_last);
    end
`endif

`ifdef DECAS_FORMAL_CORE_LANDING
    // End to end, exact mode, AXES = 1, DEGREE <= 2, one word per register: every image the
    // host sends is the set-up (docs/algorithm.md 4.6) of a segment of degree d <= DEGREE with
    // legs L1 = P1 - P0, L2 = P2 - P1 obeying the velocity rule (P0 arbitrary: the bits of X(0)
    // at and above s are free). Then the signed o_step of each segment's o_ticks add up to
    // P_d - P_0 at its o_seg_last. Bounded (BMC), see docs/formal.md.
    generate
        if (MODE != `DECAS_MODE_EXACT || AXES != 1 || DEGREE > 2 || FRAC_BITS != 0 || exact_reg_words(1) != 1) begin : g_formal_landing
            $error("decas_core: DECAS_FORMAL_CORE_LANDING needs exact mode, AXES = 1, DEGREE <= 2, FRAC_BITS = 0, S + 2 <= 32");
            decas_formal_core_landing_unsupported u_illegal ();
        end
    endgenerate
    localparam integer F_LW = M_MAX + 2;          // a leg
    localparam integer F_QW = X_WIDTH + M_MAX + 4; // wide arithmetic
    // 2^s B(h) - 2^s P0 with s = DEGREE*m (X(1) - X(0) = D_1(0)), and D_2 (section 4)
    function signed [F_QW-1:0] f_d1_0;
        input [`DECAS_HDR_M_BITS-1:0] m;
        input [`DECAS_HDR_DEGREE_BITS-1:0] d;
        input signed [F_LW-1:0] l1, l2;
        reg signed [F_QW-1:0] w1, w2;
        begin
            w1 = l1;
            w2 = l2;
            if (d == 1) f_d1_0 = w1 <<< ((DEGREE - 1) * m);
            else        f_d1_0 = ((w1 <<< (m + 1)) + (w2 - w1)) <<< ((DEGREE - 2) * m);
        end
    endfunction
    function signed [F_QW-1:0] f_d2_0;
        input [`DECAS_HDR_M_BITS-1:0] m;
        input [`DECAS_HDR_DEGREE_BITS-1:0] d;
        input signed [F_LW-1:0] l1, l2;
        reg signed [F_QW-1:0] w1, w2;
        begin
            w1 = l1;
            w2 = l2;
            if (d == 1) f_d2_0 = {F_QW{1'b0}};
            else        f_d2_0 = (w2 - w1) <<< ((DEGREE - 2) * m + 1);
        end
    endfunction

    (* anyseq *) wire signed [F_LW-1:0] f_in_l1;
    (* anyseq *) wire signed [F_LW-1:0] f_in_l2;
    wire [`DECAS_HDR_M_BITS-1:0]      f_in_m = i_ld_data[`DECAS_HDR_M_LSB +: `DECAS_HDR_M_BITS];
    wire [`DECAS_HDR_DEGREE_BITS-1:0] f_in_d = i_ld_data[`DECAS_HDR_DEGREE_LSB +: `DECAS_HDR_DEGREE_BITS];
    wire signed [F_QW-1:0] f_in_a1 = f_in_l1 < 0 ? -f_in_l1 : f_in_l1;
    wire signed [F_QW-1:0] f_in_a2 = f_in_l2 < 0 ? -f_in_l2 : f_in_l2;
    wire signed [F_QW-1:0] f_in_2m = $signed({{(F_QW-1){1'b0}}, 1'b1}) <<< f_in_m;

    // the segment of the image being loaded (from its header on), of the active segment, and
    // the end point of the segment of the last iteration
    reg [`DECAS_HDR_M_BITS-1:0]      f_ld_m;
    reg [`DECAS_HDR_DEGREE_BITS-1:0] f_ld_d;
    reg signed [F_LW-1:0]            f_ld_l1, f_ld_l2;
    reg signed [F_QW-1:0]            f_act_end, f_tick_end, f_opos;
    wire [7:0]       f_ld_s    = DEGREE * f_ld_m;
    wire [X_WIDTH-1:0] f_ld_low  = ({{(X_WIDTH-1){1'b0}}, 1'b1} << f_ld_s) - 1'b1;
    wire [X_WIDTH-1:0] f_ld_half = {{(X_WIDTH-1){1'b0}}, 1'b1} << (f_ld_s - 1'b1);
    wire signed [F_QW-1:0] f_ld_d1 = f_d1_0(f_ld_m, f_ld_d, f_ld_l1, f_ld_l2);
    wire signed [F_QW-1:0] f_ld_d2 = f_d2_0(f_ld_m, f_ld_d, f_ld_l1, f_ld_l2);
    wire signed [F_QW-1:0] f_ld_end = (f_ld_d == 1) ? f_ld_l1 : f_ld_l1 + f_ld_l2;
    wire signed [F_QW-1:0] f_ostep = o_step[0] ? (o_dir[0] ? -1 : 1) : 0;

    always @(*) if (f_ld_accept) begin
        if (f_ld_count == 0) begin
            if (f_in_d == 1) assume(f_in_l2 == 0);
            assume(f_in_a1 * $signed({1'b0, f_in_d}) <= f_in_2m);   // velocity rule
            assume(f_in_a2 * $signed({1'b0, f_in_d}) <= f_in_2m);
        end
        if (f_ld_count == 1) assume((i_ld_data[X_WIDTH-1:0] & f_ld_low) == f_ld_half);  // X(0)
        if (f_ld_count == 2) assume(i_ld_data[DIFF_WIDTH-1:0] == f_ld_d1[DIFF_WIDTH-1:0]);  // D_1(0)
        if (f_ld_count == 3) assume(i_ld_data[DIFF_WIDTH-1:0] == f_ld_d2[DIFF_WIDTH-1:0]);  // D_2
    end
    always @(posedge i_clk) begin
        if (f_ld_accept && f_ld_count == 0) begin
            f_ld_m  <= f_in_m;
            f_ld_d  <= f_in_d;
            f_ld_l1 <= f_in_l1;
            f_ld_l2 <= f_in_l2;
        end
        if (activate) f_act_end <= f_ld_end;
        if (iterate)  f_tick_end <= f_act_end;
        // signed steps of the ticks of the segment being output
        if (i_reset || (o_tick && o_seg_last)) f_opos <= {F_QW{1'b0}};
        else if (o_tick)                      f_opos <= f_opos + f_ostep;
    end
    always @(*) if (f_past_valid && !i_reset && o_seg_last) begin
        assert(f_opos + f_ostep == f_tick_end);   // exact landing at the segment's last tick
        cover(f_tick_end != 0);
        if (DEGREE == 2) cover(f_tick_end != 0 && f_ld_d == 2);
    end
`endif

    // ---- faults: the outputs that drive motors are safe (any image, any header)
    // From the clock after o_fault rises: no iteration, no activation, no step, until i_reset.
    always @(*) if (f_past_valid && o_fault) assert(!iterate && !activate);
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && $past(o_fault))
        assert(!o_tick && o_step == {AXES{1'b0}} && o_dir == {AXES{1'b0}} && !o_seg_last);
    // The code is the first fault's and never changes until reset.
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && $past(o_fault))
        assert(o_fault_code == $past(o_fault_code));
    // The rejected-frame count only counts up (saturating), and only after a rejected frame.
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        if ($past(ld_error) && $past(~&o_ld_errors)) assert(o_ld_errors == $past(o_ld_errors) + 1'b1);
        else assert(o_ld_errors == $past(o_ld_errors));
    end
    generate
        if (MODE == `DECAS_MODE_EXACT) begin : g_formal_velocity
            // The velocity check's constants belong to the active segment's m (the axes prove
            // that o_vel_bad is then exactly |D_1| > 2^s).
            always @(*) if (f_past_valid && r_active)
                assert(g_exact.r_unit == ({{(DIFF_WIDTH-1){1'b0}}, 1'b1} << (DEGREE * f_m + FRAC_BITS))
                       && g_exact.r_hi_mask == ~(g_exact.r_unit[DIFF_WIDTH-2:0] - 1'b1));
            // An iteration is never performed while an axis breaks the velocity rule.
            always @(*) if (f_past_valid) assert(!(iterate && (|g_exact.axis_vel_bad)));
        end
        if (MODE == `DECAS_MODE_RATIONAL) begin : g_formal_rational
            // An iteration is never performed while an axis fails the fault test of 7.4 (the
            // axes prove that their o_step is low then), and the fault is raised at once.
            always @(*) if (f_past_valid) assert(!(iterate && (|rat_axis_fault)));
            always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && $past(r_active && (|rat_axis_fault)))
                assert(o_fault);
        end
    endgenerate

    // ---- covers
    always @(*) if (f_past_valid && !i_reset) begin
        cover(o_seg_last);                                  // a segment ends
        cover(activate && r_active);                        // next image activated on a last edge
        if (MODE == `DECAS_MODE_PAPER) cover(o_fault);      // a paper-mode fault
        if (MODE == `DECAS_MODE_RATIONAL) cover(o_fault_code == FAULT_RAT);  // a rational fault
        cover(o_ld_errors != 0);                            // a rejected load frame
    end
`ifndef DECAS_FORMAL_CORE_LANDING
    // a velocity fault (exact mode; the landing harness sends only images that obey the rule)
    generate
        if (MODE == `DECAS_MODE_EXACT) begin : g_cover_velocity
            always @(*) if (f_past_valid && !i_reset) cover(o_fault_code == FAULT_VEL);
        end
    endgenerate
`endif
    // back to back, zero idle clocks: the next image must load during the 2^m iterations, so
    // this needs 2^M_MAX > WORDS_PER_SEGMENT (not the case for every small formal configuration)
    generate
        if ((1 << M_MAX) > WORDS_PER_SEGMENT) begin : g_cover_back_to_back
            always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !i_reset)
                cover($past(o_seg_last) && o_tick);
        end
    endgenerate
`endif
endmodule

`default_nettype wire
