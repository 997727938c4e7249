// decas_serial_core -- the exact-mode core with a serial datapath (docs/rtl.md, "Serial
// datapath"; the arithmetic of docs/algorithm.md section 4).
//
// The same load image, the same iterations and the same steps as decas_core in exact mode; only
// the iteration rate differs. The registers X, D_1 .. D_N of every axis live in block RAM as
// words of WB = DECAS_LOAD_WORD_BITS (32) bits, register t chunk c at address c*(N+1) + t, and
// one WB-bit adder per axis performs an iteration word by word, lowest chunk first and, within
// a chunk, X first:
//   X <- X + D_1,  D_t <- D_t + D_{t+1} (t = 1 .. N-1),  D_N unchanged   (mod 2^W_t),
// each sum reading the old D_{t+1} (the chunk of D_{t+1} is read before it is rewritten) and a
// carry per register from one chunk to the next. Every register is held sign-extended from its
// width W_t (W_0 = X_WIDTH) to whole words, and a sum is sign-extended from W_t when it is
// written, so that every register is the parallel core's, read as a signed number.
// An iteration takes SLOTS = (N+1)*CHUNKS read slots, CHUNKS = ceil((S+2)/WB), one per clock,
// through four stages (A: read the RAM; S: choose the active RAM's word, or the sign above the
// register's top chunk; B: add the word to the previous slot's, with the carry of the same
// register one chunk lower; C: sign-extend the sum, write it back, gather the step and the
// velocity flags) and a clock at which the results are registered:
// CLOCKS_PER_ITERATION = SLOTS + 4, the figure decas::CoreConfig::serial_clocks_per_iteration
// gives. With i_ce high and the next image pending, one iteration
// starts every CLOCKS_PER_ITERATION clocks, across segment joins too.
//
// Two RAMs per axis: the active one is iterated, the other (the shadow) takes the next image from
// the load port while the active segment runs; they swap at the activation (no idle iteration
// between segments). The header word of the shadow image is held in flip-flops.
//
// Handshake: o_iter_ready is high while an iteration can start (a segment is active, none is in
// progress, no fault). An iteration starts at an edge with i_ce and o_iter_ready high; its
// registered results (o_tick, o_step, o_dir, o_tag, o_seg_last) appear CLOCKS_PER_ITERATION - 1
// edges later, and o_iter_ready is high again from the clock after that. The load port, its
// framing and rejected-frame count, the faults (bad m, bad degree, velocity rule) and the outputs
// mean what they mean on decas_core (docs/rtl.md); the velocity check is made on the D_1 held
// before each iteration, from flags gathered while D_1 was written (by the load or by the last
// iteration).
//
// The feed governor's ports (docs/governor.md 3.2), built with D1_PORT = 1: o_d1 is a flip-flop
// copy of every axis's D_1 (D_1 lives in block RAM), taken from the load into a shadow copy,
// moved with the image at the activation, and rewritten chunk by chunk as stage C writes D_1
// (chunk c at the edge 6 + c*(N+1) edges after the start edge); o_m_onehot and o_activate mean
// what they mean on decas_core. With D1_PORT = 0 there is no copy and o_d1, o_m_onehot are 0.
//
// Parameters (illegal values stop elaboration):
//   DEGREE     1 .. DECAS_MAX_DEGREE (15): highest segment degree, the exact mode's N
//   AXES       1 .. DECAS_MAX_AXES (6)
//   M_MAX      DECAS_MIN_M .. DECAS_CORE_MAX_M (30): largest m of a segment
//   FRAC_BITS  0 .. DECAS_MAX_FRACTION_BITS (16): fraction bits of the control points
//   D1_PORT    0 or 1: 1 builds o_d1 and o_m_onehot for the feed governor (2 AXES (S+2) flip-flops more)
// The widths W_t are decas_core's (rtl/decas_exact_widths.vh, docs/algorithm.md 4.5.1).
`default_nettype none
`include "decas_defs.vh"

module decas_serial_core #(
    parameter integer DEGREE    = 3,   // highest segment degree, scale degree N (1..15)
    parameter integer AXES      = 3,   // number of axes (1..6)
    parameter integer M_MAX     = 20,  // largest m of a segment (1..30)
    parameter integer FRAC_BITS = 0,   // fraction bits F of the control points (0..16)
    parameter integer D1_PORT   = 0    // 1: the governor's o_d1 and o_m_onehot (see above)
) (
    input  wire              i_clk,
    input  wire              i_reset,      // synchronous, active high: clears everything but the RAMs
    input  wire              i_ld_valid,   // segment image word stream (docs/algorithm.md section 6)
    output wire              o_ld_ready,   // high while the shadow can take words (= no complete image pending)
    input  wire [`DECAS_LOAD_WORD_BITS-1:0] i_ld_data,  // one word of the image
    input  wire              i_ld_last,    // with i_ld_data: the last word of its image (framing)
    input  wire              i_ce,         // start an iteration at this edge (with o_iter_ready)
    output wire              o_iter_ready, // an iteration can start at this edge
    output reg               o_tick,       // registered: an iteration finished at the last clock edge
    output reg  [AXES-1:0]   o_step,       // registered, with o_tick: axis stepped in that iteration
    output reg  [AXES-1:0]   o_dir,        // registered: 1 = negative direction; 0 whenever the axis did not step
    output reg  [`DECAS_HDR_TAG_BITS-1:0] o_tag,  // registered: tag of the segment that iteration belonged to
    output reg               o_seg_last,   // registered, with o_tick: that iteration was its segment's last
    output wire              o_busy,       // a segment is active
    output wire              o_pending,    // a complete next image waits in the shadow RAMs
    output reg               o_fault,      // sticky: a fault stopped the core; cleared only by i_reset
    output reg  [`DECAS_FAULT_CODE_BITS-1:0] o_fault_code, // DECAS_FAULT_*: bad m, bad degree, velocity
    output reg  [`DECAS_LD_ERROR_COUNT_BITS-1:0] o_ld_errors, // rejected load frames (saturating)
    // For the feed governor (docs/governor.md 3.2), combinational from registers except o_activate:
    output wire              o_activate,   // a pending image becomes active at this edge
    output wire [AXES*(DEGREE*M_MAX+FRAC_BITS+2)-1:0] o_d1,  // D1_PORT: D_1 of axis a at [a*(S+2) +: S+2]; else 0
    output wire [M_MAX:0]    o_m_onehot    // D1_PORT: bit m of the active (or last) segment; 0 after reset; else 0
);
    // ---------------------------------------------------------------- derived sizes
    localparam integer WB = `DECAS_LOAD_WORD_BITS;
    localparam integer TB = `DECAS_HDR_TAG_BITS;
    localparam integer IB = 32;                          // width of a Verilog integer
    localparam integer S = DEGREE * M_MAX + FRAC_BITS;   // largest binary point s
    localparam integer X_WIDTH = S + 1;
    localparam integer DIFF_WIDTH = S + 2;
`include "decas_exact_widths.vh"
    localparam integer REGS = DEGREE + 1;                       // X, D_1 .. D_N
    localparam integer CHUNKS = (DIFF_WIDTH + WB - 1) / WB;     // words of the widest register
    localparam integer SLOTS /*verilator public*/ = REGS * CHUNKS;  // RAM reads per iteration
    /* verilator lint_off UNUSEDPARAM */ // read by the testbench only (verilator public)
    localparam integer CLOCKS_PER_ITERATION /*verilator public*/ = SLOTS + 4;
    /* verilator lint_on UNUSEDPARAM */
    localparam integer AW = (SLOTS < 2) ? 1 : $clog2(SLOTS);   // RAM address (= slot) bits
    localparam integer TW = $clog2(REGS);                       // register index bits (REGS >= 2)
    localparam integer CW = (CHUNKS < 2) ? 1 : $clog2(CHUNKS + 1);  // chunk index bits
    localparam integer SW = 10;                                 // s = N*m + F < 2^10 for any header m
    localparam integer BB = $clog2(WB);                         // bit index within a word
    localparam [IB-1:0] DEGREE_I = DEGREE;
    localparam [IB-1:0] REGS_I = DEGREE + 1;
    localparam [IB-1:0] LAST_CHUNK_I = (DIFF_WIDTH + WB - 1) / WB - 1;
    function integer reg_width;  // W_t, t = 0 (X) .. DEGREE
        input integer reg_index;
        begin
            reg_width = (reg_index == 0) ? X_WIDTH : {16'd0, EXACT_DIFF_WIDTHS[16*(reg_index-1) +: 16]};
        end
    endfunction
    function integer reg_words;  // image words of register t (X takes those of D_1)
        input integer reg_index;
        begin
            reg_words = (reg_width(reg_index == 0 ? 1 : reg_index) + WB - 1) / WB;
        end
    endfunction
    localparam integer WORDS_PER_AXIS = words_per_axis(0);
    function integer words_per_axis;
        input integer unused;
        integer k;
        begin
            words_per_axis = unused;
            for (k = 0; k < REGS; k = k + 1) words_per_axis = words_per_axis + reg_words(k);
        end
    endfunction
    localparam integer WORDS_PER_SEGMENT /*verilator public*/ = 1 + AXES * WORDS_PER_AXIS;
    localparam integer LW = $clog2(WORDS_PER_SEGMENT);          // load word counter bits

    // ---------------------------------------------------------------- parameter checks
    generate
`include "decas_core_checks.vh"
        // The chunk masks take s apart as s / WB, s mod WB: WB must be a power of two.
        if ((1 << BB) != WB) begin : g_bad_word_bits
            $error("decas_serial_core: DECAS_LOAD_WORD_BITS must be a power of two");
            decas_illegal_word_bits_serial_core u_illegal ();
        end
        if (D1_PORT != 0 && D1_PORT != 1) begin : g_bad_d1_port
            $error("decas_serial_core: D1_PORT must be 0 or 1");
            decas_illegal_parameter_serial_core_D1_PORT u_illegal ();
        end
    endgenerate

    // Per register t: its top chunk, the top bit in that chunk, and the masks that sign-extend a
    // word of that chunk from the top bit (keep: bits at and below it; sign: the bit itself).
    function [WB-1:0] keep_mask;
        input integer reg_index;
        integer k;
        begin
            for (k = 0; k < WB; k = k + 1) keep_mask[k] = (k <= (reg_width(reg_index) - 1) % WB);
        end
    endfunction
    // A word sign-extended from the bit of `sign` (one-hot) above the bits of `keep`; keep all
    // ones (sign 0) leaves it as it is. The load and the write-back extend their words with it.
    function [WB-1:0] sign_extend;
        input [WB-1:0] word;
        input [WB-1:0] keep;
        input [WB-1:0] sign;
        begin
            sign_extend = (word & keep) | (~keep & {WB{|(word & sign)}});
        end
    endfunction
    function [WB-1:0] sign_onehot;
        input integer reg_index;
        integer k;
        begin
            for (k = 0; k < WB; k = k + 1) sign_onehot[k] = (k == (reg_width(reg_index) - 1) % WB);
        end
    endfunction
    wire [CW-1:0] top_chunk [0:REGS-1];
    wire [WB-1:0] top_keep  [0:REGS-1];
    wire [WB-1:0] top_sign  [0:REGS-1];
    wire [CW-1:0] last_word [0:REGS-1];   // the image's last word of register t, minus one
    genvar g;
    generate
        for (g = 0; g < REGS; g = g + 1) begin : g_reg_table
            localparam integer TOP = (reg_width(g) - 1) / WB;
            localparam integer LAST = reg_words(g) - 1;
            localparam [IB-1:0] TOP_I = TOP;
            localparam [IB-1:0] LAST_I = LAST;
            assign top_chunk[g] = TOP_I[CW-1:0];
            assign last_word[g] = LAST_I[CW-1:0];
            assign top_keep[g]  = keep_mask(g);
            assign top_sign[g]  = sign_onehot(g);
        end
    endgenerate

    // ---------------------------------------------------------------- load port
    /* verilator lint_off UNUSEDSIGNAL */ // the header's spare bits are ignored
    reg  [WB-1:0] r_sh_hdr;          // header word of the shadow image
    /* verilator lint_on UNUSEDSIGNAL */
    reg  [LW-1:0] r_ld_count;        // words of the frame received so far
    reg           r_ld_first;        // r_ld_count == 0 (registered: the decodes below wait on no compare)
    reg           r_ld_final;        // r_ld_count == WORDS_PER_SEGMENT - 1
    reg           r_ld_skip;         // discarding the rest of a rejected frame (up to its marker)
    reg           r_pending;
    reg           r_ld_error;        // registered pulse: a frame was rejected
    reg  [AXES-1:0] r_ld_axis_oh;    // target of the next axis word: axis (one-hot), register, word
    reg           r_ld_t1;           // r_ld_t == 1: the next axis word is one of D_1's
    reg  [TW-1:0] r_ld_t;
    reg  [CW-1:0] r_ld_w;
    reg  [AW-1:0] r_ld_addr;         // = r_ld_w * REGS + r_ld_t
    reg           r_ld_above_s;      // r_ld_w > s / WB (kept up as r_ld_w counts: no comparator)
    wire          ld_at_s;           // r_ld_w == s / WB

    assign o_ld_ready = ~r_pending & ~i_reset;
    assign o_pending  = r_pending;
    wire ld_accept   = i_ld_valid & o_ld_ready;
    wire ld_last_word = r_ld_final;
    wire ld_take     = ld_accept & ~r_ld_skip & ~i_ld_last & ~ld_last_word;
    wire ld_complete = ld_accept & ~r_ld_skip &  i_ld_last &  ld_last_word;
    wire ld_bad      = ld_accept & ~r_ld_skip & (i_ld_last ^ ld_last_word);
    wire ld_header   = ld_accept & ~r_ld_skip & r_ld_first;
    wire ld_axis_word = (ld_take | ld_complete) & ~r_ld_first;
    wire ld_count_final_next = ({{(IB-LW){1'b0}}, r_ld_count} == WORDS_PER_SEGMENT - 2);
    // The next word's register and word, and their decodes, registered with them (so that a
    // word's sign extension and write do not wait for a decode of r_ld_t, r_ld_w).
    reg           r_ld_in_reg;       // X has one image word more than its width needs when W_1 has one more word than W_0
    reg           r_ld_reg_done;     // the word is register t's last image word
    reg  [WB-1:0] r_ld_keep;         // its sign extension (all ones: none)
    reg  [WB-1:0] r_ld_sign;
    wire ld_we       = ld_axis_word & r_ld_in_reg;
    wire [WB-1:0] ld_keep = r_ld_keep;
    wire [WB-1:0] ld_wdata = sign_extend(i_ld_data, r_ld_keep, r_ld_sign);
    wire ld_reg_done  = r_ld_reg_done;
    wire ld_axis_done = ld_reg_done & (r_ld_t == DEGREE_I[TW-1:0]);
    // The next (t, w) is one of four: the same (no axis word taken), the next word of t, word 0
    // of t+1, or word 0 of X (a restart, or the axis done). The decodes of the second and third
    // come from registers only; the word taken at this edge only chooses among them.
    wire ld_restart = i_reset | ld_complete | ld_bad;
    wire ld_to_w    = ~ld_restart & ld_axis_word & ~ld_reg_done;                   // (t, w+1)
    wire ld_to_t    = ~ld_restart & ld_axis_word & ld_reg_done & ~ld_axis_done;    // (t+1, 0)
    wire ld_to_x    = ld_restart | (ld_axis_word & ld_axis_done);                  // (0, 0)
    wire [CW-1:0] ld_w_up = r_ld_w + 1'b1;
    wire [TW-1:0] ld_t_up = ld_axis_done ? {TW{1'b0}} : r_ld_t + 1'b1;  // in range when used
    wire ld_top_w = (ld_w_up == top_chunk[r_ld_t]);
    wire ld_top_t = ({CW{1'b0}} == top_chunk[ld_t_up]);
    wire ld_top_x = ({CW{1'b0}} == top_chunk[0]);
    always @(posedge i_clk) begin
        if (ld_to_x) begin
            r_ld_t        <= {TW{1'b0}};
            r_ld_t1       <= 1'b0;
            r_ld_w        <= {CW{1'b0}};
            r_ld_in_reg   <= 1'b1;
            r_ld_reg_done <= (last_word[0] == {CW{1'b0}});
            r_ld_keep     <= ld_top_x ? top_keep[0] : {WB{1'b1}};
            r_ld_sign     <= ld_top_x ? top_sign[0] : {WB{1'b0}};
        end else if (ld_to_t) begin
            r_ld_t        <= ld_t_up;
            r_ld_t1       <= ({{(IB-TW){1'b0}}, ld_t_up} == 1);
            r_ld_w        <= {CW{1'b0}};
            r_ld_in_reg   <= 1'b1;
            r_ld_reg_done <= (last_word[ld_t_up] == {CW{1'b0}});
            r_ld_keep     <= ld_top_t ? top_keep[ld_t_up] : {WB{1'b1}};
            r_ld_sign     <= ld_top_t ? top_sign[ld_t_up] : {WB{1'b0}};
        end else if (ld_to_w) begin
            r_ld_w        <= ld_w_up;
            r_ld_in_reg   <= (ld_w_up <= top_chunk[r_ld_t]);
            r_ld_reg_done <= (ld_w_up == last_word[r_ld_t]);
            r_ld_keep     <= ld_top_w ? top_keep[r_ld_t] : {WB{1'b1}};
            r_ld_sign     <= ld_top_w ? top_sign[r_ld_t] : {WB{1'b0}};
        end
    end

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_sh_hdr   <= {WB{1'b0}};
            r_ld_count <= {LW{1'b0}};
            r_ld_first <= 1'b1;
            r_ld_final <= 1'b0;
            r_ld_skip  <= 1'b0;
            r_ld_error <= 1'b0;
            r_ld_axis_oh <= {{(AXES-1){1'b0}}, 1'b1};
            r_ld_addr  <= {AW{1'b0}};
            r_ld_above_s <= 1'b0;
        end else begin
            r_ld_error <= ld_bad;
            if (ld_header) r_sh_hdr <= i_ld_data;
            if (ld_take) begin
                r_ld_count <= r_ld_count + 1'b1;
                r_ld_first <= 1'b0;
                r_ld_final <= ld_count_final_next;
            end
            if (ld_complete | ld_bad) begin
                r_ld_count <= {LW{1'b0}};
                r_ld_first <= 1'b1;
                r_ld_final <= 1'b0;
            end
            if (ld_bad & ~i_ld_last) r_ld_skip <= 1'b1;            // marker missing: skip up to it
            if (ld_accept & r_ld_skip & i_ld_last) r_ld_skip <= 1'b0;
            if (ld_axis_word) begin
                r_ld_above_s <= 1'b0;  // word 0 of the next register
                if (!ld_reg_done) begin
                    r_ld_addr <= r_ld_addr + REGS_I[AW-1:0];
                    r_ld_above_s <= r_ld_above_s | ld_at_s;  // w + 1 > s/WB <=> w >= s/WB
                end else if (!ld_axis_done) begin
                    r_ld_addr <= {{(AW-TW){1'b0}}, r_ld_t + 1'b1};
                end else begin
                    r_ld_axis_oh <= r_ld_axis_oh << 1;   // after the last axis the frame ends (reset below)
                    r_ld_addr <= {AW{1'b0}};
                end
            end
            if (ld_complete | ld_bad) begin
                r_ld_above_s <= 1'b0;
                r_ld_axis_oh <= {{(AXES-1){1'b0}}, 1'b1};
                r_ld_addr <= {AW{1'b0}};
            end
        end
    end

    // The shadow header and its s = N*m + F, taken apart for the chunk masks.
    wire [`DECAS_HDR_M_BITS-1:0]      sh_m   = r_sh_hdr[`DECAS_HDR_M_LSB +: `DECAS_HDR_M_BITS];
    wire [`DECAS_HDR_DEGREE_BITS-1:0] sh_deg = r_sh_hdr[`DECAS_HDR_DEGREE_LSB +: `DECAS_HDR_DEGREE_BITS];
    wire [TB-1:0]                     sh_tag = r_sh_hdr[`DECAS_HDR_TAG_LSB +: TB];
    wire [IB-1:0] sh_m32   = {{(IB-`DECAS_HDR_M_BITS){1'b0}}, sh_m};
    wire [IB-1:0] sh_deg32 = {{(IB-`DECAS_HDR_DEGREE_BITS){1'b0}}, sh_deg};
    localparam [IB-1:0] FRAC_I = FRAC_BITS;
    localparam [SW-1:0] DEGREE_SW = DEGREE_I[SW-1:0];
    localparam [SW-1:0] FRAC_SW = FRAC_I[SW-1:0];
    wire [SW-1:0] sh_s     = {{(SW-`DECAS_HDR_M_BITS){1'b0}}, sh_m} * DEGREE_SW + FRAC_SW;
    wire [WB-1:0] sh_s_onehot_next;   // bit s mod WB
    wire [WB-1:0] sh_s_therm_next;    // bits s mod WB .. WB-1
    generate
        for (g = 0; g < WB; g = g + 1) begin : g_s_decode
            localparam [BB-1:0] BIT = g;
            assign sh_s_onehot_next[g] = (sh_s[BB-1:0] == BIT);
            if (g == WB - 1) begin : g_top
                assign sh_s_therm_next[g] = 1'b1;
            end else begin : g_below
                assign sh_s_therm_next[g] = (sh_s[BB-1:0] <= BIT);
            end
        end
    endgenerate
    // Masks of chunk c for the velocity check at s: hi = bits >= s, unit = 2^s.
    wire [SW-BB-1:0] ld_w_wide = {{(SW-BB-CW){1'b0}}, r_ld_w};
    // s taken apart one clock after the header word: the image's D_1 words come at least two
    // words after it (the header, X), and the activation later still.
    reg  [SW-BB-1:0] sh_s_chunk;
    reg  [WB-1:0]    sh_s_onehot;
    reg  [WB-1:0]    sh_s_therm;
    always @(posedge i_clk) begin
        sh_s_chunk  <= sh_s[SW-1:BB];
        sh_s_onehot <= sh_s_onehot_next;
        sh_s_therm  <= sh_s_therm_next;
    end
    // (r_ld_above_s is exact for the words of D_1: it restarts at 0 with every register, after
    // sh_s_chunk holds this header's s.)
    assign ld_at_s = (ld_w_wide == sh_s_chunk);
    wire [WB-1:0] ld_hi   = r_ld_above_s ? {WB{1'b1}} : ld_at_s ? sh_s_therm : {WB{1'b0}};
    wire [WB-1:0] ld_unit = ld_at_s ? sh_s_onehot : {WB{1'b0}};
    wire ld_d1_word = ld_we & r_ld_t1;

    // ---------------------------------------------------------------- control
    reg              r_active;
    reg  [M_MAX:0]   r_cnt;       // 2^m - 2 - j at iteration j: negative (msb) at the last
    reg  [TB-1:0]    r_tag;
    reg              r_bank;      // index of the active RAM of every axis
    reg  [SW-BB-1:0] r_s_chunk;   // the active segment's s, taken apart
    reg  [WB-1:0]    r_s_onehot;
    reg  [WB-1:0]    r_s_therm;
    wire [AXES-1:0]  axis_vel_bad;
    wire             vel_bad = r_active & (|axis_vel_bad);
    wire             halted  = o_fault | vel_bad;
    reg              r_run;       // stage A: a slot is being read
    reg  [AW-1:0]    r_a_slot;    // stage A: the slot (= RAM address), its register and chunk
    reg  [TW-1:0]    r_a_t;
    reg  [CW-1:0]    r_a_c;
    // Stage B adds the word read for slot (t, c) to the previous slot's word (register t-1,
    // chunk c); stage C sign-extends the sum, writes it back and gathers the step and the
    // velocity flags. The r_b_* and r_c_* registers carry the slot's decodes along.
    reg              r_sel_valid;   // stage S: the word of the slot read at the last edge is being chosen
    reg              r_sel_first;   // chunk 0: no carry in
    reg              r_sel_present; // register t_S has chunk c_S (else its sign extends it)
    reg              r_sel_dir;     // the word is the top chunk of D_1: its sign is the direction
    reg              r_sel_last;    // the iteration's last slot
    reg              r_sel_write;   // register t_S - 1 has chunk c_S: write its sum
    reg              r_sel_x;       // t_S = 1: the sum is X's
    reg              r_sel_d1;      // t_S = 2: the sum is D_1's
    reg  [AW-1:0]    r_sel_waddr;   // the address of register t_S - 1, chunk c_S (the previous slot)
    reg  [WB-1:0]    r_sel_keep;    // sign extension of that sum (all ones: none)
    reg  [WB-1:0]    r_sel_sign;
    reg  [WB-1:0]    r_sel_hi;      // chunk c_S's bits >= s
    reg  [WB-1:0]    r_sel_unit;    // chunk c_S's bit s
    reg  [CW-1:0]    r_sel_c;       // chunk c_S (for the D_1 copy)
    reg              r_sel_slot0;   // slot 0 of the iteration
    reg              r_b_slot0;
    reg              r_c_slot0;
    reg              r_b_valid;   // stage B: the word chosen at the last edge is being added
    reg              r_b_last;
    reg              r_b_write;
    reg              r_b_x;
    reg              r_b_d1;
    reg  [AW-1:0]    r_b_waddr;
    reg  [WB-1:0]    r_b_keep;
    reg  [WB-1:0]    r_b_sign;
    reg  [WB-1:0]    r_b_hi;
    reg  [WB-1:0]    r_b_unit;
    reg  [CW-1:0]    r_b_c;
    /* verilator lint_off UNUSEDSIGNAL */ // read by the D_1 copy only (D1_PORT = 1)
    reg  [CW-1:0]    r_c_c;
    /* verilator lint_on UNUSEDSIGNAL */
    reg              r_c_valid;   // stage C: the sum of the slot added at the last edge
    reg              r_c_last;
    reg              r_c_write;
    reg              r_c_x;
    reg              r_c_d1;
    reg  [AW-1:0]    r_c_waddr;
    reg  [WB-1:0]    r_c_keep;
    reg  [WB-1:0]    r_c_sign;
    reg  [WB-1:0]    r_c_hi;
    reg  [WB-1:0]    r_c_unit;

    assign o_iter_ready = r_active & ~halted & ~r_run & ~r_sel_valid & ~r_b_valid & ~r_c_valid;
    wire start  = o_iter_ready & i_ce;
    wire finish = r_c_valid & r_c_last;
    wire last   = r_cnt[M_MAX];
    wire activate = r_pending & ~halted & (~r_active | (finish & last));
    assign o_busy = r_active;
    assign o_activate = activate;

    // Header rules checked at activation (as decas_core): a bad image is taken but not run.
    wire bad_m   = (sh_m32 < `DECAS_MIN_M) || (sh_m32 > M_MAX);
    wire bad_deg = (sh_deg32 < 1) || (sh_deg32 > DEGREE);
    wire [M_MAX:0] new_cnt;   // 2^m - 2
    generate
        for (g = 0; g <= M_MAX; g = g + 1) begin : g_cnt
            assign new_cnt[g] = (g >= 1) && (sh_m32 > g);
        end
    endgenerate

    // Stage A's decodes of the slot (t, c) being read, registered into stage B.
    wire [SW-BB-1:0] a_c_wide = {{(SW-BB-CW){1'b0}}, r_a_c};
    wire [TW-1:0] a_t_below = r_a_t - 1'b1;                  // the register written in stage B
    wire a_write = (r_a_t != {TW{1'b0}}) && (r_a_c <= top_chunk[a_t_below]);
    wire a_sx    = (r_a_c == top_chunk[a_t_below]);
    wire a_last_t = (r_a_t == DEGREE_I[TW-1:0]);
    wire a_last_slot = a_last_t & (r_a_c == LAST_CHUNK_I[CW-1:0]);
    wire [IB-1:0] a_t32 = {{(IB-TW){1'b0}}, r_a_t};
    wire a_x  = (a_t32 == 1);   // the slot reads D_1 and adds it to X
    wire a_d1 = (a_t32 == 2);   // the slot reads D_2 and adds it to D_1

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_pending <= 1'b0;
            r_active  <= 1'b0;
            r_cnt     <= {(M_MAX+1){1'b0}};
            r_tag     <= {TB{1'b0}};
            r_bank    <= 1'b0;
            r_s_chunk <= {(SW-BB){1'b0}};
            r_s_onehot <= {WB{1'b0}};
            r_s_therm <= {WB{1'b0}};
            r_run     <= 1'b0;
            r_a_slot  <= {AW{1'b0}};
            r_a_t     <= {TW{1'b0}};
            r_a_c     <= {CW{1'b0}};
            r_sel_valid <= 1'b0;
            r_sel_first <= 1'b0;
            r_sel_present <= 1'b0;
            r_sel_dir   <= 1'b0;
            r_sel_last  <= 1'b0;
            r_sel_write <= 1'b0;
            r_sel_x     <= 1'b0;
            r_sel_d1    <= 1'b0;
            r_sel_waddr <= {AW{1'b0}};
            r_sel_keep  <= {WB{1'b1}};
            r_sel_sign  <= {WB{1'b0}};
            r_sel_hi    <= {WB{1'b0}};
            r_sel_unit  <= {WB{1'b0}};
            r_sel_c     <= {CW{1'b0}};
            r_sel_slot0 <= 1'b0;
            r_b_slot0   <= 1'b0;
            r_c_slot0   <= 1'b0;
            r_b_valid <= 1'b0;
            r_b_last  <= 1'b0;
            r_b_write <= 1'b0;
            r_b_x     <= 1'b0;
            r_b_d1    <= 1'b0;
            r_b_waddr <= {AW{1'b0}};
            r_b_keep  <= {WB{1'b1}};
            r_b_sign  <= {WB{1'b0}};
            r_b_hi    <= {WB{1'b0}};
            r_b_unit  <= {WB{1'b0}};
            r_b_c     <= {CW{1'b0}};
            r_c_c     <= {CW{1'b0}};
            r_c_valid <= 1'b0;
            r_c_last  <= 1'b0;
            r_c_write <= 1'b0;
            r_c_x     <= 1'b0;
            r_c_d1    <= 1'b0;
            r_c_waddr <= {AW{1'b0}};
            r_c_keep  <= {WB{1'b1}};
            r_c_sign  <= {WB{1'b0}};
            r_c_hi    <= {WB{1'b0}};
            r_c_unit  <= {WB{1'b0}};
        end else begin
            if (ld_complete) r_pending <= 1'b1;
            else if (activate) r_pending <= 1'b0;
            if (activate) begin
                r_active   <= ~(bad_m | bad_deg);
                r_cnt      <= new_cnt;
                r_tag      <= sh_tag;
                r_bank     <= ~r_bank;
                r_s_chunk  <= sh_s_chunk;
                r_s_onehot <= sh_s_onehot;
                r_s_therm  <= sh_s_therm;
            end else if (finish) begin
                r_cnt <= r_cnt - 1'b1;
                if (last) r_active <= 1'b0;
            end
            // stage A: slots 0 .. SLOTS-1 from the start edge on
            if (start) begin
                r_run    <= 1'b1;
                r_a_slot <= {AW{1'b0}};
                r_a_t    <= {TW{1'b0}};
                r_a_c    <= {CW{1'b0}};
            end else if (r_run) begin
                if (a_last_slot) r_run <= 1'b0;
                r_a_slot <= r_a_slot + 1'b1;
                if (a_last_t) begin
                    r_a_t <= {TW{1'b0}};
                    r_a_c <= r_a_c + 1'b1;
                end else begin
                    r_a_t <= r_a_t + 1'b1;
                end
            end
            // stage S: the slot read by stage A
            r_sel_valid   <= r_run;
            r_sel_first   <= (r_a_c == {CW{1'b0}});
            r_sel_present <= (r_a_c <= top_chunk[r_a_t]);
            r_sel_dir     <= a_x & (r_a_c == LAST_CHUNK_I[CW-1:0]);
            r_sel_last    <= a_last_slot;
            r_sel_write   <= a_write;
            r_sel_x       <= a_x;
            r_sel_d1      <= a_d1;
            r_sel_waddr   <= r_a_slot - 1'b1;
            r_sel_keep    <= a_sx ? top_keep[a_t_below] : {WB{1'b1}};
            r_sel_sign    <= a_sx ? top_sign[a_t_below] : {WB{1'b0}};
            r_sel_hi      <= (a_c_wide > r_s_chunk) ? {WB{1'b1}} : (a_c_wide == r_s_chunk) ? r_s_therm : {WB{1'b0}};
            r_sel_unit    <= (a_c_wide == r_s_chunk) ? r_s_onehot : {WB{1'b0}};
            r_sel_c       <= r_a_c;
            r_sel_slot0   <= (r_a_slot == {AW{1'b0}});
            // stage B: the slot whose word stage S chose
            r_b_valid <= r_sel_valid;
            r_b_last  <= r_sel_last;
            r_b_write <= r_sel_write;
            r_b_x     <= r_sel_x;
            r_b_d1    <= r_sel_d1;
            r_b_waddr <= r_sel_waddr;
            r_b_keep  <= r_sel_keep;
            r_b_sign  <= r_sel_sign;
            r_b_hi    <= r_sel_hi;
            r_b_unit  <= r_sel_unit;
            r_b_c     <= r_sel_c;
            r_b_slot0 <= r_sel_slot0;
            // stage C: the slot added by stage B
            r_c_valid <= r_b_valid;
            r_c_last  <= r_b_last;
            r_c_write <= r_b_write;
            r_c_x     <= r_b_x;
            r_c_d1    <= r_b_d1;
            r_c_waddr <= r_b_waddr;
            r_c_keep  <= r_b_keep;
            r_c_sign  <= r_b_sign;
            r_c_hi    <= r_b_hi;
            r_c_unit  <= r_b_unit;
            r_c_c     <= r_b_c;
            r_c_slot0 <= r_b_slot0;
        end
    end

    // The governor's one-hot m, set at the activation as decas_core's r_m_onehot.
    generate
        if (D1_PORT == 1) begin : g_m_port
            reg  [M_MAX:0] r_m_onehot;
            wire [M_MAX:0] new_m_onehot;
            for (g = 0; g <= M_MAX; g = g + 1) begin : g_m_onehot
                assign new_m_onehot[g] = (sh_m32 == g);
            end
            always @(posedge i_clk) begin
                if (i_reset) r_m_onehot <= {(M_MAX+1){1'b0}};
                else if (activate) r_m_onehot <= new_m_onehot;
            end
            assign o_m_onehot = r_m_onehot;
        end else begin : g_no_m_port
            assign o_m_onehot = {(M_MAX+1){1'b0}};
        end
    endgenerate

    // ---------------------------------------------------------------- axes
    wire [AXES-1:0] step_now;
    wire [AXES-1:0] step_held;   // r_step of every axis
    wire [AXES-1:0] dir_now;
    generate
        for (g = 0; g < AXES; g = g + 1) begin : g_axis
            wire ld_we_axis = ld_we & r_ld_axis_oh[g];
            wire it_we      = r_c_valid & r_c_write;
            wire [WB-1:0] rd0;
            wire [WB-1:0] rd1;
            wire [WB-1:0] sum_sx;
            // r_bank = 1: RAM 1 is active (iterated), RAM 0 takes the load.
            decas_serial_ram #(.WIDTH(WB), .DEPTH(SLOTS), .AW(AW)) u_ram0 (
                .i_clk  (i_clk),
                .i_we   (r_bank ? ld_we_axis : it_we),
                .i_waddr(r_bank ? r_ld_addr : r_c_waddr),
                .i_wdata(r_bank ? ld_wdata : sum_sx),
                .i_raddr(r_a_slot),
                .o_rdata(rd0)
            );
            decas_serial_ram #(.WIDTH(WB), .DEPTH(SLOTS), .AW(AW)) u_ram1 (
                .i_clk  (i_clk),
                .i_we   (r_bank ? it_we : ld_we_axis),
                .i_waddr(r_bank ? r_c_waddr : r_ld_addr),
                .i_wdata(r_bank ? sum_sx : ld_wdata),
                .i_raddr(r_a_slot),
                .o_rdata(rd1)
            );
            // The slot REGS slots back was the same register one chunk lower: its carry out is
            // this slot's carry in (stage B), and its word's top bit is the sign that extends a
            // register above its top chunk (stage S). Two shift registers of REGS bits keep both.
            // Stage S: the word of the active RAM, or the sign above the register's top chunk;
            // registered, so that stage B is the adder alone (docs/rtl.md, "Serial datapath").
            reg  [WB-1:0]     r_cur;      // the slot's word, chosen
            reg  [REGS-1:0]   r_signs;    // top bit of the last REGS slots' words
            reg               r_dir;      // the old D_1's sign
            wire [WB-1:0] rd  = r_bank ? rd1 : rd0;
            wire [WB-1:0] cur = r_sel_present ? rd : {WB{r_signs[REGS-1]}};
            // Stage B.
            reg  [WB-1:0]     r_prev;     // the previous slot's word: the accumulator of this one
            reg  [REGS-1:0]   r_carries;  // carry out of the last REGS slots' sums, newest in bit 0
            // The carry in, chosen a clock ahead (stage S): the slot REGS back finished stage B
            // at least a clock before this one's stage S (REGS >= 2), newest-but-one in bit REGS-2.
            reg           r_cin;
            wire          cin = r_cin;
            wire [WB:0]   sum = {1'b0, r_prev} + {1'b0, r_cur} + {{WB{1'b0}}, cin};
            // Stage C.
            reg  [WB-1:0]     r_c_sum;
            reg               r_c_old_s;  // bit s of the accumulator (of the old X for the step)
            reg               r_step;     // bit s of X changed in a chunk so far
            reg               r_all0, r_all1, r_unit;  // the new D_1's bits >= s: all 0, all 1; D_1 = 2^s
            reg               r_vel_bad;  // the held D_1 breaks the velocity rule
            reg               r_sh_all0, r_sh_all1, r_sh_unit;  // the same for the shadow image's D_1
            assign sum_sx = sign_extend(r_c_sum, r_c_keep, r_c_sign);
            // The step and the flags read the sum's bits within its register (r_c_keep), where
            // the sign extension changes nothing: bit s of X, bits s .. W_1-1 of D_1 (s <= S < W_1 - 1),
            // so they need not wait for it.
            wire x_term = r_c_x & (r_c_old_s ^ (|(r_c_sum & r_c_unit)));
            wire [WB-1:0] hi_in = r_c_hi & r_c_keep;
            wire [WB-1:0] d1_hi = r_c_sum & hi_in;
            wire all0_now = r_all0 & ~(r_c_d1 & (|d1_hi));
            wire all1_now = r_all1 & ~(r_c_d1 & (d1_hi != hi_in));
            wire unit_now = r_unit & ~(r_c_d1 & ((r_c_sum & r_c_keep) != r_c_unit));
            assign step_now[g] = r_step | x_term;
            assign step_held[g] = r_step;
            assign dir_now[g]  = r_dir;
            assign axis_vel_bad[g] = r_vel_bad;
            wire [WB-1:0] ld_hi_in = ld_hi & ld_keep;   // the same for the load: bits within D_1
            wire [WB-1:0] ld_d1_hi = i_ld_data & ld_hi_in;
            always @(posedge i_clk) begin
                if (i_reset) begin
                    r_cur     <= {WB{1'b0}};
                    r_cin     <= 1'b0;
                    r_prev    <= {WB{1'b0}};
                    r_carries <= {REGS{1'b0}};
                    r_signs   <= {REGS{1'b0}};
                    r_dir     <= 1'b0;
                    r_c_sum   <= {WB{1'b0}};
                    r_c_old_s <= 1'b0;
                    r_step    <= 1'b0;
                    r_all0    <= 1'b1;
                    r_all1    <= 1'b1;
                    r_unit    <= 1'b1;
                    r_vel_bad <= 1'b0;
                    r_sh_all0 <= 1'b1;
                    r_sh_all1 <= 1'b1;
                    r_sh_unit <= 1'b1;
                end else begin
                    if (r_sel_valid) begin
                        r_cin   <= ~r_sel_first & r_carries[REGS-2];
                        r_cur   <= cur;
                        r_signs <= {r_signs[REGS-2:0], cur[WB-1]};
                        if (r_sel_dir) r_dir <= cur[WB-1];
                    end
                    if (r_b_valid) begin
                        r_prev    <= r_cur;
                        r_carries <= {r_carries[REGS-2:0], sum[WB]};
                    end
                    r_c_sum <= sum[WB-1:0];
                    r_c_old_s <= |(r_prev & r_b_unit);
                    // Slot 0 (X, chunk 0) adds nothing to the step or the flags: it starts them
                    // afresh (not the start edge, whose i_ce comes late in the clock).
                    if (r_c_valid) begin
                        r_step <= ~r_c_slot0 & step_now[g];
                        r_all0 <= r_c_slot0 | all0_now;
                        r_all1 <= r_c_slot0 | all1_now;
                        r_unit <= r_c_slot0 | unit_now;
                    end
                    // D_1 changes only with DEGREE >= 2 (D_N is constant).
                    if (activate) r_vel_bad <= ~(r_sh_all0 | r_sh_all1 | r_sh_unit);
                    // With DEGREE >= 3 the last slot (reading D_N) writes no D_1 word, so the
                    // flags are complete a clock before it: no compare on the path to r_vel_bad.
                    else if (finish && DEGREE >= 3) r_vel_bad <= ~(r_all0 | r_all1 | r_unit);
                    else if (finish && DEGREE == 2) r_vel_bad <= ~(all0_now | all1_now | unit_now);
                    if (ld_header) begin
                        r_sh_all0 <= 1'b1;
                        r_sh_all1 <= 1'b1;
                        r_sh_unit <= 1'b1;
                    end else if (ld_d1_word && ld_we_axis) begin
                        r_sh_all0 <= r_sh_all0 & ~(|ld_d1_hi);
                        r_sh_all1 <= r_sh_all1 & (ld_d1_hi == ld_hi_in);
                        r_sh_unit <= r_sh_unit & ((i_ld_data & ld_keep) == ld_unit);
                    end
                end
            end
            // The governor's copy of D_1 (D1_PORT): the shadow takes the image's D_1 words, the
            // copy takes the shadow at the activation and every D_1 word stage C writes back.
            if (D1_PORT == 1) begin : g_d1_copy
                reg [CHUNKS*WB-1:0] r_d1_shadow;
                reg [CHUNKS*WB-1:0] r_d1;
                always @(posedge i_clk) begin
                    if (i_reset) begin
                        r_d1_shadow <= {(CHUNKS*WB){1'b0}};
                        r_d1        <= {(CHUNKS*WB){1'b0}};
                    end else begin
                        if (ld_d1_word && ld_we_axis) r_d1_shadow[r_ld_w*WB +: WB] <= ld_wdata;
                        if (activate) r_d1 <= r_d1_shadow;
                        else if (it_we && r_c_d1) r_d1[r_c_c*WB +: WB] <= sum_sx;
                    end
                end
                assign o_d1[g*DIFF_WIDTH +: DIFF_WIDTH] = r_d1[DIFF_WIDTH-1:0];
                if (CHUNKS*WB > DIFF_WIDTH) begin : g_d1_sext
                    /* verilator lint_off UNUSEDSIGNAL */ // the bits above W_1 repeat its sign
                    wire [CHUNKS*WB-DIFF_WIDTH-1:0] unused_sext = r_d1[CHUNKS*WB-1:DIFF_WIDTH];
                    /* verilator lint_on UNUSEDSIGNAL */
                end
            end else begin : g_no_d1_copy
                assign o_d1[g*DIFF_WIDTH +: DIFF_WIDTH] = {DIFF_WIDTH{1'b0}};
            end
        end
    endgenerate

    // ---------------------------------------------------------------- outputs
    // With DEGREE >= 2 the last slot (reading D_N) writes no word of X, so the step is complete
    // a clock before the end: no compare on the path to o_step.
    wire [AXES-1:0] step_final = (DEGREE >= 2) ? step_held : step_now;
    localparam integer FB = `DECAS_FAULT_CODE_BITS;
    localparam [31:0] FAULT_NONE_32 = `DECAS_FAULT_NONE;
    localparam [31:0] FAULT_M_32    = `DECAS_FAULT_BAD_M;
    localparam [31:0] FAULT_DEG_32  = `DECAS_FAULT_BAD_DEGREE;
    localparam [31:0] FAULT_VEL_32  = `DECAS_FAULT_VELOCITY;
    always @(posedge i_clk) begin
        if (i_reset) begin
            o_tick       <= 1'b0;
            o_step       <= {AXES{1'b0}};
            o_dir        <= {AXES{1'b0}};
            o_tag        <= {TB{1'b0}};
            o_seg_last   <= 1'b0;
            o_fault      <= 1'b0;
            o_fault_code <= FAULT_NONE_32[FB-1:0];
            o_ld_errors  <= {`DECAS_LD_ERROR_COUNT_BITS{1'b0}};
        end else begin
            if (r_ld_error && ~&o_ld_errors) o_ld_errors <= o_ld_errors + 1'b1;
            o_tick     <= finish;
            o_step     <= finish ? step_final : {AXES{1'b0}};
            o_dir      <= finish ? (dir_now & step_final) : {AXES{1'b0}};
            o_seg_last <= finish & last;
            if (finish) o_tag <= r_tag;
            if (!o_fault) begin
                if (activate & bad_m) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_M_32[FB-1:0];
                end else if (activate & bad_deg) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_DEG_32[FB-1:0];
                end else if (vel_bad) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_VEL_32[FB-1:0];
                end
            end
        end
    end

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job serial_core): the iteration schedule. At most one
    // iteration is in flight; its slots go through stages A, S, B, C in order, one per clock; it
    // ends exactly SLOTS + 2 clocks after its start (o_tick one edge later: CLOCKS_PER_ITERATION
    // - 1 edges after the start edge); the active RAM and the segment change only between
    // iterations; no iteration starts while the core is halted; the fault is sticky; the step
    // outputs only with a tick. The arithmetic is the lockstep's (tests/lockstep/
    // test_serial_core.cpp), not this job's.
`ifdef DECAS_FORMAL_SERIAL_CORE
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);

    // f_age: clocks since the start edge of the iteration in flight (0 in the clock after it).
    reg          f_inflight = 1'b0;
    reg [AW+1:0] f_age = {(AW+2){1'b0}};
    always @(posedge i_clk) begin
        if (i_reset) begin
            f_inflight <= 1'b0;
            f_age      <= {(AW+2){1'b0}};
        end else if (start) begin
            f_inflight <= 1'b1;
            f_age      <= {(AW+2){1'b0}};
        end else if (finish) begin
            f_inflight <= 1'b0;
        end else if (f_inflight) begin
            f_age <= f_age + 1'b1;
        end
    end
    localparam [AW+1:0] F_SLOTS = SLOTS;
    wire [IB-1:0] f_slot_of_a = {{(IB-CW){1'b0}}, r_a_c} * REGS + {{(IB-TW){1'b0}}, r_a_t};

    always @(*) if (f_past_valid && !i_reset) begin
        // one iteration at a time, its stages in order
        assert((r_run || r_sel_valid || r_b_valid || r_c_valid) == f_inflight);
        if (r_run) begin
            assert(r_active);
            assert({{(IB-AW-2){1'b0}}, f_age} == {{(IB-AW){1'b0}}, r_a_slot});
            assert(f_slot_of_a == {{(IB-AW){1'b0}}, r_a_slot});
            assert(r_a_t <= DEGREE_I[TW-1:0]);
            assert(r_a_c <= LAST_CHUNK_I[CW-1:0]);
        end
        if (r_sel_valid) assert(f_age >= 1 && f_age <= F_SLOTS);
        if (r_sel_valid) assert(r_sel_last == (f_age == F_SLOTS));
        if (r_sel_valid && !r_run) assert(r_sel_last);
        if (r_b_valid) assert(f_age >= 2 && f_age <= F_SLOTS + 1);
        if (r_b_valid) assert(r_b_last == (f_age == F_SLOTS + 1));
        if (r_b_valid && !r_sel_valid) assert(r_b_last);
        if (r_sel_valid && r_b_valid) assert(!r_b_last);
        if (r_c_valid) assert(f_age >= 3 && f_age <= F_SLOTS + 2);
        if (r_c_valid) assert(r_c_last == (f_age == F_SLOTS + 2));
        if (r_c_valid && !r_b_valid) assert(r_c_last);
        if (r_b_valid && r_c_valid) assert(!r_c_last);
        // the end comes SLOTS + 2 clocks after the start
        if (finish) assert(f_inflight && f_age == F_SLOTS + 2);
        // a segment is active through its iterations; it changes only at their end
        if (f_inflight) assert(r_active);
        if (activate) assert(!r_run && !r_sel_valid && !r_b_valid);
        if (activate && r_active) assert(finish && last);
        // the load takes words only into the shadow, never while an image is pending
        if (ld_we) assert(!r_pending);
        // the load's registered count decodes (and the count in range, which makes them inductive)
        assert({{(IB-LW){1'b0}}, r_ld_count} <= WORDS_PER_SEGMENT - 1);
        assert(r_ld_first == (r_ld_count == {LW{1'b0}}));
        assert(r_ld_final == ({{(IB-LW){1'b0}}, r_ld_count} == WORDS_PER_SEGMENT - 1));
        assert(r_ld_t1 == ({{(IB-TW){1'b0}}, r_ld_t} == 1));
        assert($onehot0(r_ld_axis_oh));
        // no iteration starts while halted, none while one is in flight
        if (o_iter_ready) assert(!halted && !f_inflight && r_active);
        // the step outputs come with a tick only
        assert((o_step & ~{AXES{o_tick}}) == {AXES{1'b0}});
        assert((o_dir & ~o_step) == {AXES{1'b0}});
    end
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !i_reset) begin
        // the active RAM and the segment's constants stay during an iteration
        if ($past(f_inflight) && !$past(finish)) begin
            assert(r_bank == $past(r_bank));
            assert(r_s_chunk == $past(r_s_chunk));
            assert(r_tag == $past(r_tag));
        end
        // the fault is sticky, and so is its code
        if ($past(o_fault)) assert(o_fault && o_fault_code == $past(o_fault_code));
        // o_tick exactly one edge after the end
        assert(o_tick == $past(finish));
    end
    always @(posedge i_clk) if (f_past_valid && !i_reset) begin
        cover(o_tick && o_seg_last);
        cover(o_tick && $past(activate && r_active));   // the next segment activated at the end of the last
        cover(o_fault && o_fault_code == FAULT_VEL_32[FB-1:0]);
        cover(o_tick && o_step[0]);
    end
`endif
`endif
endmodule

`default_nettype wire
