// decas_governor -- the feed governor of the exact-mode core (docs/governor.md, sections 1-4).
//
// Decides, clock by clock, whether the core iterates (o_ce, wired to the core's i_ce), so that
// the tool moves along the exact curve at the commanded feed with trapezoid ramps:
//   * the norm pipeline (decas_gov_norm, section 2) turns the core's D_1 registers into the
//     path length c of an iteration, P clocks after the sample;
//   * the budget B grows by the feed V each clock and is charged the exact c of every fired
//     iteration when its sample leaves the pipeline (F[P]); o_ce fires when B covers the
//     iterations in flight and the next one, B >= (n+1) c 2^SH (section 3);
//   * V ramps by a towards the target T (cruise Vc, exit Vx from iteration kd on; 0 while
//     i_feed_hold is high: the feed hold of the card, a stop along the path at the ramp rate a);
//   * the segment profiles (section 4) arrive through their own double-buffered load port
//     (decas_load_buffer, DECAS_GOV_PROFILE_WORDS words) and become active with the image
//     (i_activate); no profile pending at an activation is a sticky fault;
//   * with STOP_AHEAD (section 3.3, decas_gov_stop) the target is also 0 when the stopping
//     distance reaches the length still queued (the card's queue, i_ahead, the pending and the
//     active segments), so that the tool slows down to the floor before the queue runs dry.
// Everything here is additions, comparisons, constant shifts and muxes: the one product,
// (n+1) c, is a shift-add of c by the few bits of n+1, computed one clock ahead from the value
// the norm register takes next (o_norm_next), so o_ce is a comparison of registers (see
// "Decision" below; the formal block proves it equal to the formula of section 3).
//
// States, every clock (section 3, priority from the top):
//   hold     o_fault, i_core_fault, !i_enable: nothing moves (V, B, F, n, k, warm), no fire
//   idle     !i_busy: V, B, F, n, k <- 0, warm <- P; no fire
//   warm-up  warm > 0: warm <- warm - 1; no fire
//   running  (a profile is valid: it always is here, an activation without one faults)
// and at any state, on i_activate: the pending profile becomes active, k <- 0; none pending
// raises o_fault (DECAS_GOV_FAULT_NO_PROFILE) at that edge.
//
// Parameters (as decas_core; the widths of section 1 are derived):
//   DEGREE  1 .. DECAS_MAX_DEGREE: the core's DEGREE (binary point s = DEGREE*m + FRAC_BITS)
//   AXES    1 .. DECAS_MAX_AXES
//   M_MAX   DECAS_MIN_M .. DECAS_CORE_MAX_M
//   FRAC_BITS the core's FRAC_BITS (docs/algorithm.md 4.7; passed to decas_gov_norm)
//   STOP_AHEAD 0: no stop ahead (i_ahead unused; section 3 exactly); 1: section 3.3
// Derived (docs/governor.md 1): NW = CF+AXES+2, P = 1+(AXES-1)n, VW = CF+AXES+SH,
// BW = VW + clog2(P+2) + 1, CAP = 2^(BW-1) - 1; k is M_MAX+2 bits.
`default_nettype none
`include "decas_defs.vh"

module decas_governor #(
    parameter integer DEGREE = 3,   // the core's DEGREE
    parameter integer AXES   = 3,   // the core's AXES
    parameter integer M_MAX  = 20,  // the core's M_MAX
    parameter integer FRAC_BITS = 0, // the core's FRAC_BITS
    parameter integer STOP_AHEAD = 0 // 1: slow down ahead of the queue's end (docs/governor.md 3.3)
) (
    input  wire              i_clk,
    input  wire              i_reset,      // synchronous, active high: clears every register
    input  wire              i_enable,     // low: hold (nothing moves, no fire); activations are still served
    input  wire              i_feed_hold,  // high: the target T is 0 (V ramps down by a to 0, then the budget runs out)
    // profile load port (docs/governor.md 4; framing as the core's image, docs/rtl.md)
    input  wire              i_gv_valid,
    output wire              o_gv_ready,   // = !o_gv_pending && !i_reset
    input  wire [`DECAS_LOAD_WORD_BITS-1:0] i_gv_data,
    input  wire              i_gv_last,    // with i_gv_data: the profile's last (7th) word
    output wire              o_gv_pending, // a complete profile waits for the next activation
    // from the core (exact mode)
    input  wire              i_busy,       // the core's o_busy
    input  wire              i_activate,   // the core's o_activate (combinational, depends on o_ce)
    input  wire              i_core_fault, // the core's o_fault: hold
    input  wire              i_iter_ready, // the core can start an iteration (the serial core's o_iter_ready; 1 for decas_core)
    input  wire [AXES*(DEGREE*M_MAX+FRAC_BITS+2)-1:0] i_d1,  // the core's o_d1
    input  wire [M_MAX:0]    i_m_onehot,   // the core's o_m_onehot
    // STOP_AHEAD: the running sum of the lengths L of the whole segments committed to the card's
    // queue (decas_ahead_length; mod 2^RW)
    input  wire [M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_STOP_AHEAD_LOG2:0] i_ahead,
    // decision and status
    output wire              o_ce,         // iterate at this edge (combinational from registers)
    output reg               o_fault,      // sticky: a segment was activated with no profile pending
    output reg  [`DECAS_FAULT_CODE_BITS-1:0] o_fault_code,  // DECAS_GOV_FAULT_*
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_BUDGET_SHIFT-1:0] o_feed,  // V (VW bits)
    output wire              o_at_target,  // V = T (combinational): V does not ramp at this edge
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_BUDGET_SHIFT
                 + $clog2(1 + (AXES-1)*`DECAS_GOV_CORDIC_STAGES + 2):0] o_budget,       // B (BW bits, signed)
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+1:0] o_norm,  // c, the norm register (NW bits, >= 0)
    output reg  [`DECAS_LD_ERROR_COUNT_BITS-1:0] o_ld_errors  // rejected profile frames (saturating)
);
    // ---------------------------------------------------------------- sizes (section 1)
    localparam integer WB = `DECAS_LOAD_WORD_BITS;
    localparam integer CF = `DECAS_GOV_NORM_FRAC_BITS;
    localparam integer NS = `DECAS_GOV_CORDIC_STAGES;
    localparam integer SH = `DECAS_GOV_BUDGET_SHIFT;
    localparam integer PW_WORDS = `DECAS_GOV_PROFILE_WORDS;
    localparam integer NW /*verilator public*/ = CF + AXES + 2;
    localparam integer P  /*verilator public*/ = 1 + (AXES - 1) * NS;
    localparam integer VW /*verilator public*/ = CF + AXES + SH;
    localparam integer BW /*verilator public*/ = VW + $clog2(P + 2) + 1;
    localparam integer NB = $clog2(P + 1);         // n, warm: 0 .. P
    localparam integer MB = $clog2(P + 3);         // multipliers n+1 .. n+2 <= P+2
    localparam integer QW = NW - 1 + MB;           // (n+2) c < 2^QW (c < 2^(NW-1))
    localparam integer HW = BW - SH;               // floor(B / 2^SH), signed
    localparam integer KW = M_MAX + 2;             // k: at most 2^M_MAX + 1 fires per segment
`include "decas_gov_widths.vh"                  // LW: L, a segment's length; RW: i_ahead (section 3.3)
    localparam integer FB = `DECAS_FAULT_CODE_BITS;
    localparam [31:0] P_32 = P;
    localparam [31:0] FAULT_NONE_32 = `DECAS_GOV_FAULT_NONE;
    localparam [31:0] FAULT_NO_PROFILE_32 = `DECAS_GOV_FAULT_NO_PROFILE;
    localparam [FB-1:0] FAULT_NONE = FAULT_NONE_32[FB-1:0];
    localparam [FB-1:0] FAULT_NO_PROFILE = FAULT_NO_PROFILE_32[FB-1:0];

    generate
        if (DEGREE < 1 || DEGREE > `DECAS_MAX_DEGREE) begin : g_bad_degree
            $error("decas_governor: DEGREE must be 1 .. DECAS_MAX_DEGREE");
            decas_illegal_parameter_DEGREE u_illegal ();
        end
        if (AXES < 1 || AXES > `DECAS_MAX_AXES) begin : g_bad_axes
            $error("decas_governor: AXES must be 1 .. DECAS_MAX_AXES");
            decas_illegal_parameter_AXES u_illegal ();
        end
        if (M_MAX < `DECAS_MIN_M || M_MAX > `DECAS_CORE_MAX_M) begin : g_bad_m_max
            $error("decas_governor: M_MAX must be DECAS_MIN_M .. DECAS_CORE_MAX_M");
            decas_illegal_parameter_M_MAX u_illegal ();
        end
        if (STOP_AHEAD != 0 && STOP_AHEAD != 1) begin : g_bad_stop_ahead
            $error("decas_governor: STOP_AHEAD must be 0 or 1");
            decas_illegal_parameter_STOP_AHEAD u_illegal ();
        end
        // the profile layout of section 4: V, a and L in two words each, kd in one, k fits kd's word
        if (PW_WORDS != 9 || VW > 2 * WB || KW > WB || LW > 2 * WB) begin : g_bad_profile_layout
            $error("decas_governor: the profile layout of docs/governor.md 4 does not fit the constants");
            decas_illegal_governor_profile_layout u_illegal ();
        end
    endgenerate

    // ---------------------------------------------------------------- profile double buffer
`ifdef FORMAL
    wire [$clog2(PW_WORDS)-1:0] f_gv_count;
    wire                        f_gv_skip;
`endif
    wire                      gv_pending;
    wire                      gv_error;
    /* verilator lint_off UNUSEDSIGNAL */ // the words' bits above VW (and above k's width in kd's word are compared, not dropped) are ignored
    wire [WB*PW_WORDS-1:0]    profile;
    /* verilator lint_on UNUSEDSIGNAL */
    wire                      take = i_activate & gv_pending;
    decas_load_buffer #(.WORDS(PW_WORDS), .WORD_BITS(WB)) u_profile (
        .i_clk    (i_clk),
        .i_reset  (i_reset),
        .i_valid  (i_gv_valid),
        .o_ready  (o_gv_ready),
        .i_data   (i_gv_data),
        .i_last   (i_gv_last),
        .i_take   (take),
        .o_pending(gv_pending),
        .o_image  (profile),
        .o_error  (gv_error),
        /* verilator lint_off PINCONNECTEMPTY */ // the profile has no decodes kept as it arrives
        .o_shift  ()
        /* verilator lint_on PINCONNECTEMPTY */
`ifdef FORMAL
        ,
        .f_count  (f_gv_count),
        .f_skip   (f_gv_skip)
`endif
    );
    assign o_gv_pending = gv_pending;
    wire [VW-1:0] new_vc  = profile[0*WB +: VW];   // words 0-1
    wire [VW-1:0] new_vx  = profile[2*WB +: VW];   // words 2-3
    wire [VW-1:0] new_acc = profile[4*WB +: VW];   // words 4-5
    wire [WB-1:0] new_kd  = profile[6*WB +: WB];   // word 6
    wire [LW-1:0] new_len = profile[`DECAS_GOV_PROFILE_LEN_WORD*WB +: LW];   // words 7-8 (section 3.3)
    wire [RW-1:0] ahead   = i_ahead;

    // ---------------------------------------------------------------- norm (section 2)
    wire [NW-1:0] c;
    wire [NW-1:0] c_next;
`ifndef DECAS_FORMAL_GOVERNOR_FREE_NORM
    decas_gov_norm #(.DEGREE(DEGREE), .AXES(AXES), .M_MAX(M_MAX), .FRAC_BITS(FRAC_BITS)) u_norm (
        .i_clk      (i_clk),
        .i_reset    (i_reset),
        .i_d1       (i_d1),
        .i_m_onehot (i_m_onehot),
        .o_norm     (c),
        .o_norm_next(c_next)
    );
`else
    // Formal only (job governor_a2): the norm is any sequence of values >= 0 (the properties
    // of the decision hold for every norm); decas_gov_norm is proved on its own (gov_norm_a2).
    (* anyseq *) wire [NW-1:0] f_any_norm;
    reg [NW-1:0] f_norm_reg;
    assign c_next = i_reset ? {NW{1'b0}} : f_any_norm;
    always @(*) assume(!f_any_norm[NW-1]);
    always @(posedge i_clk) f_norm_reg <= c_next;
    assign c = f_norm_reg;
    /* verilator lint_off UNUSEDSIGNAL */
    wire f_unused_core = &{1'b0, i_d1, i_m_onehot};
    /* verilator lint_on UNUSEDSIGNAL */
`endif
    assign o_norm = c;

    // ---------------------------------------------------------------- registers
    reg               r_valid;        // a profile is active
    reg  [VW-1:0]     r_vc, r_vx, r_acc;
    reg  [WB-1:0]     r_kd;
    reg  [VW-1:0]     r_v;            // V
    reg  signed [BW-1:0] r_b;         // B
    reg  [P:1]        r_f;            // F[1..P]: fired 1 .. P clocks ago
    reg  [NB-1:0]     r_n;            // F[1] + .. + F[P]
    reg  [KW-1:0]     r_k;            // fires in the active segment
    reg               r_kd_reached;   // r_k >= r_kd (the exit speed's iteration is reached)
    reg  [NB-1:0]     r_warm;         // clocks left before the pipeline is fresh
    reg  [QW-1:0]     r_q0, r_q1;     // (n - F[1] + 1) c and (n - F[1] + 2) c (see Decision)

    wire hold    = o_fault | i_core_fault | ~i_enable | (i_busy & (r_warm == {NB{1'b0}}) & ~r_valid);
    wire idle    = ~hold & ~i_busy;
    wire warming = ~hold & i_busy & (r_warm != {NB{1'b0}});
    wire running = ~hold & i_busy & (r_warm == {NB{1'b0}});

    // ---------------------------------------------------------------- decision
    // fire = B >= (n+1) c 2^SH  <=>  floor(B / 2^SH) >= (n+1) c. With n = (n - F[1]) + F[1],
    // (n+1) c is r_q0 (F[1] = 0) or r_q1 (F[1] = 1), both registered at the last edge from the
    // base n - F[1] and the c of this clock (then c_next), so fire is a compare of registers.
    wire signed [HW-1:0] b_hi = r_b[BW-1:SH];
    localparam integer CW = (HW > QW + 1 ? HW : QW + 1) + 1;   // signed compare width
    wire signed [CW-1:0] b_hi_w = {{(CW-HW){b_hi[HW-1]}}, b_hi};
    wire signed [CW-1:0] q0_w = {{(CW-QW){1'b0}}, r_q0};
    wire signed [CW-1:0] q1_w = {{(CW-QW){1'b0}}, r_q1};
    wire covers = r_f[1] ? (b_hi_w >= q1_w) : (b_hi_w >= q0_w);
    // The serial core takes an iteration only while ready (docs/governor.md 3.2); the budget
    // goes on growing while it is not, so the next fire comes as soon as it is.
    wire fire = running & covers & i_iter_ready;
    assign o_ce = fire;

    // The base n - F[1] of the next clock (n' - F'[1]): running n - F[P] (F'[1] = fire),
    // idle 0 (F' = 0), otherwise F holds: n - F[1].
    // (In reset: 0, and c_next is 0, so r_q0 = r_q1 = 0 after reset.) The multipliers below
    // add 1 and 2 to each candidate and choose last; the formal checker reads base_next.
`ifdef FORMAL
    wire [NB-1:0] base_next = i_reset ? {NB{1'b0}}
                            : running ? r_n - {{(NB-1){1'b0}}, r_f[P]}
                            : idle    ? {NB{1'b0}}
                            :           r_n - {{(NB-1){1'b0}}, r_f[1]};
`endif
    // (base+1) c_next and (base+2) c_next: shift-adds of c_next by the MB bits of the
    // multipliers, each summed as a balanced tree (MT leaves, heap order: node i has children
    // 2i+1 and 2i+2), so that a multiply is log2 MT adders deep, not MB.
    localparam integer MT = 1 << $clog2(MB);   // leaves: MB padded to a power of two
    wire [QW-1:0] c_next_w = {{(QW-NW+1){1'b0}}, c_next[NW-2:0]};
    wire [2*QW-1:0] products;                 // {(base+2) c_next, (base+1) c_next}
    genvar pj;
    generate
        for (pj = 0; pj < 2; pj = pj + 1) begin : g_product
            localparam [MT-1:0] ADD = pj + 1;
            // base_next + ADD, with the adds done on the candidates (registers) and the choice
            // last: the state (through i_enable) is late in the clock
            wire [MT-1:0] if_running = {{(MT-NB){1'b0}}, r_n - {{(NB-1){1'b0}}, r_f[P]}} + ADD;
            wire [MT-1:0] if_held    = {{(MT-NB){1'b0}}, r_n - {{(NB-1){1'b0}}, r_f[1]}} + ADD;
            wire [MT-1:0] multiplier = i_reset ? ADD : running ? if_running : idle ? ADD : if_held;
            reg  [QW*(2*MT-1)-1:0] tree;      // node i at [i*QW +: QW]
            integer q;
            always @(*) begin
                tree = {QW*(2*MT-1){1'b0}};
                for (q = 0; q < MB; q = q + 1)
                    if (multiplier[q]) tree[(MT-1+q)*QW +: QW] = c_next_w << q;
                for (q = MT - 2; q >= 0; q = q - 1)
                    tree[q*QW +: QW] = tree[(2*q+1)*QW +: QW] + tree[(2*q+2)*QW +: QW];
            end
            assign products[pj*QW +: QW] = tree[QW-1:0];
        end
    endgenerate
    wire [QW-1:0] q0_next = products[QW-1:0];
    wire [QW-1:0] q1_next = products[2*QW-1:QW];
    /* verilator lint_off UNUSEDSIGNAL */ // the norm's sign bit is always 0 (formal: decas_gov_norm)
    wire unused_c_sign = c_next[NW-1];
    /* verilator lint_on UNUSEDSIGNAL */

    // ---------------------------------------------------------------- budget, ramp
    // B + V - charge 2^SH, saturated at CAP (and at -CAP-1, which operation never reaches:
    // docs/governor.md 3), computed two bits wider than B.
    localparam integer EW = BW + 2;
    wire [NW-1:0] charge = r_f[P] ? c : {NW{1'b0}};
    wire signed [EW-1:0] b_sum = $signed({{2{r_b[BW-1]}}, r_b})
                               + $signed({{(EW-VW){1'b0}}, r_v})
                               - $signed({{(EW-NW-SH){1'b0}}, charge, {SH{1'b0}}});
    localparam signed [EW-1:0] CAP_W = {{3{1'b0}}, {(BW-1){1'b1}}};   // 2^(BW-1) - 1
    localparam signed [EW-1:0] FLOOR_W = -CAP_W - 1;
    // saturation by bit tests: above CAP / below -CAP-1 exactly when the bits from BW-1 up are
    // not a sign extension
    wire b_high = ~b_sum[EW-1] & (|b_sum[EW-2:BW-1]);   // b_sum > CAP
    wire b_low  =  b_sum[EW-1] & ~(&b_sum[EW-2:BW-1]);  // b_sum < -CAP-1
    wire signed [BW-1:0] b_clamped = b_high ? CAP_W[BW-1:0] : b_low ? FLOOR_W[BW-1:0] : b_sum[BW-1:0];

    // T = 0 in a feed hold, else Vx from iteration kd on, else Vc; V moves towards T by at most a,
    // without overshoot.
    // (k >= kd is the register r_kd_reached, kept equal to it at every edge below: the compare
    // is then off the path from V through the ramp back to V.)
    // With STOP_AHEAD: 0 also while the stop ahead ramps down (section 3.3).
    wire           stop_down;
    wire [VW-1:0]  target = (i_feed_hold | stop_down) ? {VW{1'b0}} : r_kd_reached ? r_vx : r_vc;
    // V <- V + clamp(T - V, -a, a): V + a when T > V + a, V - a when T < V - a, else T. V + a and
    // V - a do not depend on T, so the path from V back to V is one adder and one compare.
    wire [VW:0]    v_up   = {1'b0, r_v} + {1'b0, r_acc};   // V + a (no wrap)
    wire [VW:0]    v_down = {1'b0, r_v} - {1'b0, r_acc};   // V - a, negative when bit VW is set
    wire           ramp_up   = {1'b0, target} > v_up;
    wire           ramp_down = ~v_down[VW] & (target < v_down[VW-1:0]);
    // (the sum chosen lies between V and T: VW bits)
    wire [VW-1:0]  v_next = ramp_up ? v_up[VW-1:0] : ramp_down ? v_down[VW-1:0] : target;

    // ---------------------------------------------------------------- stop ahead (section 3.3)
    generate
        if (STOP_AHEAD != 0) begin : g_stop
            /* verilator lint_off UNUSEDSIGNAL */ // registered for the status; the target uses stop_down
            wire stopping;
            /* verilator lint_on UNUSEDSIGNAL */
            decas_gov_stop #(.AXES(AXES), .M_MAX(M_MAX)) u_stop (
                .i_clk        (i_clk),
                .i_reset      (i_reset),
                .i_hold       (hold),
                .i_idle       (idle),
                .i_running    (running),
                .i_take       (take),
                .i_pending_len(new_len),
                .i_charge     (charge),
                .i_v          (r_v),
                .i_v_next     (v_next),
                .i_ramp_down  (ramp_down),
                .i_b_hi       (b_hi),
                .i_ahead      (ahead),
                .o_stop       (stopping),
                .o_stop_down  (stop_down)
            );
        end else begin : g_no_stop
            assign stop_down = 1'b0;
            /* verilator lint_off UNUSEDSIGNAL */ // section 3 exactly: no stop ahead, L and the queue's lengths unused
            wire unused_stop = &{1'b0, ahead, new_len};
            /* verilator lint_on UNUSEDSIGNAL */
        end
    endgenerate

    // k >= kd after the edge: reset, activation and idle set k to 0 (and an activation kd to the
    // new profile's), a fire counts k up (not at saturation), and kd changes only at those.
    wire [WB:0]    k_plus1 = {1'b0, {{(WB-KW){1'b0}}, r_k}} + 1'b1;
    wire           k_up    = fire & ~&r_k;
    wire [WB-1:0]  kd_after_activation = gv_pending ? new_kd : r_kd;
    wire           kd_reached_next = i_reset    ? 1'b1
                                   : i_activate ? (kd_after_activation == {WB{1'b0}})
                                   : idle       ? (r_kd == {WB{1'b0}})
                                   : k_up       ? (k_plus1 >= {1'b0, r_kd})
                                   :              r_kd_reached;
    always @(posedge i_clk) r_kd_reached <= kd_reached_next;

    // the products, cleared by reset through c_next = 0 (no reset branch of their own)
    always @(posedge i_clk) begin
        r_q0 <= q0_next;
        r_q1 <= q1_next;
    end

    // F[1] <- fire, F[i+1] <- F[i]
    wire [P:1] f_shifted;
    generate
        if (P == 1) begin : g_f1
            assign f_shifted = fire;
        end else begin : g_fp
            assign f_shifted = {r_f[P-1:1], fire};
        end
    endgenerate

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_valid <= 1'b0;
            r_vc    <= {VW{1'b0}};
            r_vx    <= {VW{1'b0}};
            r_acc   <= {VW{1'b0}};
            r_kd    <= {WB{1'b0}};
            r_v     <= {VW{1'b0}};
            r_b     <= {BW{1'b0}};
            r_f     <= {P{1'b0}};
            r_n     <= {NB{1'b0}};
            r_k     <= {KW{1'b0}};
            r_warm  <= P_32[NB-1:0];
            o_fault      <= 1'b0;
            o_fault_code <= FAULT_NONE;
            o_ld_errors  <= {`DECAS_LD_ERROR_COUNT_BITS{1'b0}};
        end else begin
            if (gv_error && ~&o_ld_errors) o_ld_errors <= o_ld_errors + 1'b1;
            if (idle) begin
                r_v    <= {VW{1'b0}};
                r_b    <= {BW{1'b0}};
                r_f    <= {P{1'b0}};
                r_n    <= {NB{1'b0}};
                r_k    <= {KW{1'b0}};
                r_warm <= P_32[NB-1:0];
            end else if (warming) begin
                r_warm <= r_warm - 1'b1;
            end else if (running) begin
                r_b <= b_clamped;
                r_v <= v_next;
                r_f <= f_shifted;
                r_n <= r_n + {{(NB-1){1'b0}}, fire} - {{(NB-1){1'b0}}, r_f[P]};
                if (fire && ~&r_k) r_k <= r_k + 1'b1;   // saturation: unreachable (<= 2^M_MAX + 1)
            end
            // activation, in every state: the pending profile becomes the segment's
            if (i_activate) begin
                r_k <= {KW{1'b0}};
                if (gv_pending) begin
                    r_valid <= 1'b1;
                    r_vc    <= new_vc;
                    r_vx    <= new_vx;
                    r_acc   <= new_acc;
                    r_kd    <= new_kd;
                end else if (!o_fault) begin
                    o_fault      <= 1'b1;
                    o_fault_code <= FAULT_NO_PROFILE;
                end
            end
        end
    end
    assign o_feed   = r_v;
    assign o_at_target = target == r_v;
    assign o_budget = r_b;

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md). DECAS_FORMAL_GOVERNOR: this module is the top under
    // test with free core inputs (i_busy, i_activate, i_d1, ... any sequence; i_activate only
    // as the core can raise it: not while busy unless the governor fires).
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
`ifdef DECAS_FORMAL_GOVERNOR
    generate
        if (AXES > 2) begin : g_formal_axes
            // the norm's sign (and so the products) is proved for one CORDIC only
            $error("decas_governor: the formal harness covers AXES <= 2");
            decas_formal_governor_axes_unsupported u_illegal ();
        end
    endgenerate
    always @(*) if (!f_past_valid) assume(i_reset);
    // the core activates while busy only on an iteration edge (decas_core: activate while
    // r_active needs iterate, i.e. i_ce), or (decas_serial_core) at the end of its last
    // iteration, while it is not ready
    always @(*) if (i_busy && i_activate) assume(fire || !i_iter_ready);
`endif

    // popcount of F
    reg [NB-1:0] f_ones;
    integer f_i;
    always @(*) begin
        f_ones = {NB{1'b0}};
        for (f_i = 1; f_i <= P; f_i = f_i + 1) f_ones = f_ones + {{(NB-1){1'b0}}, r_f[f_i]};
    end
    localparam integer FW = BW + QW + 4;   // wide enough for every product below
    // small * c as shift-add over the MB bits of small (z3 is slow on multiplications, and
    // on proving two differently built products equal)
    function [QW-1:0] f_mul;
        input [MB-1:0] small;
        input [NW-2:0] cc;
        integer k;
        begin
            f_mul = {QW{1'b0}};
            for (k = 0; k < MB; k = k + 1) if (small[k]) f_mul = f_mul + ({{(QW-NW+1){1'b0}}, cc} << k);
        end
    endfunction
    wire [MB-1:0]        f_n    = {{(MB-NB){1'b0}}, r_n};
    wire [QW-1:0]        f_n1_c = f_mul(f_n + 1'b1, c[NW-2:0]);              // (n+1) c
    wire signed [FW-1:0] f_need = {{(FW-QW-SH){1'b0}}, f_n1_c, {SH{1'b0}}};  // (n+1) c 2^SH
    wire signed [FW-1:0] f_b    = r_b;

    // the base n - F[1] the products were registered with (the same expressions as the RTL's,
    // so the solver sees the same shift-add; the link to n is a separate, linear assertion)
    reg [NB-1:0] f_base;
    always @(posedge i_clk) f_base <= base_next;
    wire [MB-1:0] f_mul0 = {{(MB-NB){1'b0}}, f_base} + {{(MB-1){1'b0}}, 1'b1};
    wire [MB-1:0] f_mul1 = {{(MB-NB){1'b0}}, f_base} + {{(MB-2){1'b0}}, 2'd2};
    always @(*) if (f_past_valid) begin
        assert(f_base == r_n - {{(NB-1){1'b0}}, r_f[1]});
        assert(r_q0 == f_mul(f_mul0, c[NW-2:0]));
        assert(r_q1 == f_mul(f_mul1, c[NW-2:0]));
    end

    always @(*) if (f_past_valid) begin
        // n is the number of iterations in flight
        assert(r_n == f_ones);
        assert(r_warm <= P_32[NB-1:0]);
        // the registered products are (n+1) c for the F[1] of this clock
        assert(!c[NW-1]);
        // the decision is the formula of docs/governor.md 3
        assert(fire == (running && i_iter_ready && f_b >= f_need));
        // no fire while idle, warming up, without a valid profile, after a fault, disabled
        if (!i_busy || r_warm != 0 || !r_valid || o_fault || i_core_fault || !i_enable) assert(!o_ce);
        // the fault code says why exactly when there is a fault
        assert(o_fault == (o_fault_code != FAULT_NONE));
        if (o_fault) assert(o_fault_code == FAULT_NO_PROFILE);
        // B within [-CAP-1, CAP]: the wide sum is saturated, never wrapped
        if (b_sum > CAP_W) assert(b_clamped == CAP_W[BW-1:0]);
        // a profile was taken before any fire (the k counter never saturates in operation)
        if (running) assert(r_valid);
    end

    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        // sticky fault, raised only by an activation without a pending profile
        if ($past(o_fault)) assert(o_fault && o_fault_code == $past(o_fault_code));
        if (!$past(o_fault) && o_fault) assert($past(i_activate && !gv_pending));
        if ($past(i_activate && !gv_pending)) assert(o_fault);
        // V moves towards T by at most a and never past it; it changes only while running
        // (idle clears it)
        if ($past(running)) begin
            if ($past(r_v) <= $past(target)) assert(r_v >= $past(r_v) && r_v <= $past(target));
            if ($past(r_v) >= $past(target)) assert(r_v <= $past(r_v) && r_v >= $past(target));
            assert({1'b0, r_v} <= {1'b0, $past(r_v)} + {1'b0, $past(r_acc)});
            assert({1'b0, $past(r_v)} <= {1'b0, r_v} + {1'b0, $past(r_acc)});
            // exactly V + clamp(T - V, -a, a) (docs/governor.md 3)
            if ({1'b0, $past(target)} > {1'b0, $past(r_v)} + {1'b0, $past(r_acc)})
                assert(r_v == $past(r_v) + $past(r_acc));
            else if ({1'b0, $past(target)} + {1'b0, $past(r_acc)} < {1'b0, $past(r_v)})
                assert(r_v == $past(r_v) - $past(r_acc));
            else
                assert(r_v == $past(target));
            // a feed hold never speeds up, and a stop stays a stop
            if ($past(i_feed_hold)) assert(r_v <= $past(r_v));
            if ($past(i_feed_hold) && $past(r_v) == 0) assert(r_v == 0);
            // B grows by V minus the charge of the fire P clocks ago (saturated at CAP)
            assert(r_b == $past(b_clamped));
            if ($past(b_sum) <= CAP_W && $past(b_sum) >= FLOOR_W) assert($signed({{2{r_b[BW-1]}}, r_b}) == $past(b_sum));
        end else if ($past(idle)) begin
            assert(r_v == 0 && r_b == 0 && r_n == 0 && r_f == 0 && r_warm == P_32[NB-1:0]);
        end else begin
            assert(r_v == $past(r_v) && r_b == $past(r_b) && r_f == $past(r_f) && r_n == $past(r_n));
            if ($past(warming)) assert(r_warm == $past(r_warm) - 1'b1);
            else                assert(r_warm == $past(r_warm));
        end
        // F shifts the decision in while running
        if ($past(running)) assert(r_f[1] == $past(fire));
        // k: fires since the activation
        if ($past(i_activate)) assert(r_k == 0);
        else if ($past(running && fire && ~&r_k)) assert(r_k == $past(r_k) + 1'b1);
        else if (!$past(idle)) assert(r_k == $past(r_k));
        // the register that stands for k >= kd
        assert(r_kd_reached == ({{(WB-KW){1'b0}}, r_k} >= r_kd));
        // the profile changes only at an activation with one pending
        if (!$past(take)) assert(r_vc == $past(r_vc) && r_vx == $past(r_vx) && r_acc == $past(r_acc) && r_kd == $past(r_kd));
        // warm-up: after a busy rise from idle there are P clocks without a fire
        if ($past(idle) && i_busy) assert(r_warm == P_32[NB-1:0]);
    end

    always @(*) if (f_past_valid && !i_reset) begin
        cover(fire);
        cover(fire && r_f[1]);
        cover(o_fault);
        cover(running && !fire && r_v != 0);
    end
`endif
endmodule

`default_nettype wire
