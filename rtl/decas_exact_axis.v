// decas_exact_axis -- one axis of the exact mode (docs/algorithm.md section 4).
//
// Registers X (= D_0, XW bits) and D_1 .. D_N (D_t is W_t bits, W_1 = DW), loaded in parallel
// from the segment image at activation. One iteration (i_iter) updates all of them from the old
// values:
//   X <- X + D_1,  D_t <- D_t + D_{t+1} (t = 1 .. N-1),  D_N unchanged   (mod 2^width),
// with D_{t+1} sign-extended from W_{t+1} to W_t bits. Section 4.5.1 proves that under the
// velocity rule D_t (t >= 2) always fits signed in W_t bits when W_t < W_{t-1}, so this is
// bit-exact with full-width registers.
// The step of the iteration is X[s] xor X'[s], s = N*m + F, selected by the one-hot i_m_onehot
// (bit m set); the direction is the sign of the old D_1 (1 = negative). o_step/o_dir are
// combinational from the registers: the core registers them at the iteration's edge.
// o_vel_bad says that D_1, read as a signed DW-bit number, is outside [-2^s, 2^s] (the velocity
// rule of docs/algorithm.md 4.3 broken by the image): the next iteration could move the axis by
// more than one step, which bit s alone would not see. It uses two per-segment constants of the
// core, i_hi_mask (bits s .. DW-2 set) and i_unit (2^s), so no shifter is needed here. It is a
// fast form (FAST_VEL_CHECK = 1) that keeps the core's halt off the adders: the axis gives the
// check of the D_1 that a load (o_vel_bad_ld: the image's D_1 with the load's constant
// i_ld_unit and its complement i_ld_unit_n) and an iteration (o_vel_bad_it) would leave, and
// the core registers them. Where W_2 < DW two offset registers E_lo = D_1 + 2^s and
// E_hi = D_1 - 2^s - 1 are kept with D_1, so that the check of D_1 + D_2 is the signs of
// E_lo + D_2 and E_hi + D_2: one carry chain from registers each, beside D_1's own adder (docs/rtl.md
// "Exact mode: the velocity check").
// With FAST_VEL_CHECK = 0 the check is combinational from the D_1 register only (fewer LCs;
// o_vel_bad_ld and o_vel_bad_it are 0, the core does not read them).
// o_d1 is the D_1 register as held (the feed governor's norm samples it, docs/governor.md 2).
//
// Parameters (the core derives the widths, docs/algorithm.md sections 4.5, 4.5.1):
//   N       scale degree (the core's DEGREE), number of difference registers D_1 .. D_N
//   M_MAX   largest m; bit s = N*m + F of X exists for every m <= M_MAX
//   F       fraction bits of the control points (the core's FRAC_BITS, docs/algorithm.md 4.7):
//           the binary point is s = N*m + F
//   XW      width of X, N*M_MAX + F + 1
//   DW      width of D_1, N*M_MAX + F + 2
//   DWS     W_t of D_t at [16*(t-1) +: 16], t = 1 .. N (W_1 = DW, W_t <= W_{t-1}, W_t >= 2)
//   IW      width of i_init, XW + W_1 + .. + W_N
//   FAST_VEL_CHECK  1: o_vel_bad_ld and o_vel_bad_it from carry chains of DW+1 bits (two for the
//           load; two offset registers E_lo, E_hi of DW+1 bits with their adders where W_2 < DW);
//           0: only the combinational o_vel_bad (docs/rtl.md "Exact mode: the velocity check")
`default_nettype none

module decas_exact_axis #(
    parameter integer      N     = 3,    // scale degree (DEGREE)
    parameter integer      M_MAX = 20,   // largest m
    parameter integer      F     = 0,    // fraction bits (binary point s = N*m + F)
    parameter integer      XW    = 61,   // X width = N*M_MAX + F + 1
    parameter integer      DW    = 62,   // D_1 width = N*M_MAX + F + 2
    parameter [16*N-1:0]   DWS   = 48'h0019_002C_003E,  // W_3, W_2, W_1 of (3, 20)
    parameter integer      IW    = 192,  // width of i_init, XW + W_1 + .. + W_N
    parameter integer      FAST_VEL_CHECK = 1  // 1: the check of the next D_1 for the core's register, 0: combinational only
) (
    input  wire                  i_clk,
    input  wire                  i_reset,     // synchronous: clears the registers
    input  wire                  i_load,      // load i_init (activation of a segment)
    input  wire                  i_iter,      // perform one iteration (ignored when i_load)
    input  wire [IW-1:0]         i_init,       // X at [XW-1:0], D_t at [init_lsb(t) +: W_t]
    input  wire [M_MAX:0]        i_m_onehot,  // bit m set: m of the active segment
    input  wire [DW-2:0]         i_hi_mask,   // bits s .. DW-2 set (s = N*m + F of the active segment)
    input  wire [DW-1:0]         i_unit,      // 2^s
    input  wire [DW-1:0]         i_ld_unit,    // i_unit of the segment loaded at i_load
    input  wire [DW-1:0]         i_ld_unit_n,  // ~i_ld_unit (a register of the core: no inverter before the chain)
    output wire                  o_step,      // this iteration steps the axis
    output wire                  o_dir,       // 1 = negative direction (only meaningful with o_step)
    output wire                  o_vel_bad,   // D_1 outside [-2^s, 2^s]
    output wire                  o_vel_bad_ld, // FAST_VEL_CHECK = 1: o_vel_bad after a load at this edge
    output wire                  o_vel_bad_it, // FAST_VEL_CHECK = 1: o_vel_bad after an iteration at this edge
    output wire [DW-1:0]         o_d1         // the D_1 register (for the feed governor's norm)
);
    function integer width_of;  // W_t of D_t, t = reg_index
        input integer reg_index;
        begin
            width_of = {16'd0, DWS[16*(reg_index-1) +: 16]};
        end
    endfunction
    function integer init_lsb;  // where D_t starts in i_init, t = reg_index
        input integer reg_index;
        integer k;
        begin
            init_lsb = XW;
            for (k = 1; k < reg_index; k = k + 1) init_lsb = init_lsb + width_of(k);
        end
    endfunction
    function integer widths_ok;  // of D_1 .. D_n
        input integer n;
        integer k;
        begin
            widths_ok = (width_of(1) == DW) ? 1 : 0;
            for (k = 2; k <= n; k = k + 1)
                if (width_of(k) < 2 || width_of(k) > width_of(k - 1)) widths_ok = 0;
        end
    endfunction
    generate
        if (FAST_VEL_CHECK != 0 && FAST_VEL_CHECK != 1) begin : g_bad_fast_vel_check
            $error("decas_exact_axis: FAST_VEL_CHECK must be 0 or 1");
            decas_illegal_parameter_exact_axis_fast_vel_check u_illegal ();
        end
        if (F < 0 || XW != N * M_MAX + F + 1 || DW != N * M_MAX + F + 2 || widths_ok(N) == 0 || IW != init_lsb(N + 1)) begin : g_bad_widths
            $error("decas_exact_axis: widths inconsistent with N, M_MAX and F");
            decas_illegal_parameter_exact_axis_widths u_illegal ();
        end
    endgenerate

    // D_1 .. D_N, laid out like i_init: D_t at [init_lsb(t) +: W_t].
    wire [IW-1:XW] regs;
    wire [DW-1:0] d1 = regs[XW +: DW];
    wire [DW-1:0] d1_iter;   // the D_1 an iteration writes (D_1 itself when N = 1)
    reg  [XW-1:0] r_x;
    wire [XW-1:0] x_next = r_x + d1[XW-1:0];

    always @(posedge i_clk) begin
        if (i_reset)     r_x <= {XW{1'b0}};
        else if (i_load) r_x <= i_init[XW-1:0];
        else if (i_iter) r_x <= x_next;
    end

    genvar t;
    generate
        for (t = 1; t <= N; t = t + 1) begin : g_d
            localparam integer W = width_of(t);
            // the layout as localparams: computed at elaboration (Verilator evaluates a
            // function call in a part-select every clock)
            localparam integer LSB = init_lsb(t);
            reg [W-1:0] r;
            assign regs[LSB +: W] = r;
            if (t < N) begin : g_add
                // D_{t+1}, sign-extended from its W_{t+1} bits to the W bits of D_t
                localparam integer WN = width_of(t + 1);
                localparam integer LSB_N = init_lsb(t + 1);
                wire [WN-1:0] next_d = regs[LSB_N +: WN];
                wire [W-1:0]  next_ext;
                if (WN == W) begin : g_same
                    assign next_ext = next_d;
                end else begin : g_ext
                    assign next_ext = {{(W-WN){next_d[WN-1]}}, next_d};
                end
                wire [W-1:0] sum = r + next_ext;
                always @(posedge i_clk) begin
                    if (i_reset)     r <= {W{1'b0}};
                    else if (i_load) r <= i_init[LSB +: W];
                    else if (i_iter) r <= sum;
                end
                if (t == 1) begin : g_d1_iter
                    assign d1_iter = sum;
                end
            end else begin : g_const
                always @(posedge i_clk) begin
                    if (i_reset)     r <= {W{1'b0}};
                    else if (i_load) r <= i_init[LSB +: W];
                end
                if (t == 1) begin : g_d1_iter
                    assign d1_iter = d1;
                end
            end
        end
    endgenerate

    // Candidates for the step: bit s = N*m + F of X xor X' for m = 0 .. M_MAX (m = 0 is never
    // selected by a legal header; it is bit F to keep the vector regular).
    wire [M_MAX:0] cand;
    genvar m;
    generate
        for (m = 0; m <= M_MAX; m = m + 1) begin : g_cand
            assign cand[m] = r_x[N*m + F] ^ x_next[N*m + F];
        end
    endgenerate

    decas_bit_select #(.WIDTH(M_MAX + 1)) u_sel (
        .i_bits  (cand),
        .i_onehot(i_m_onehot),
        .o_bit   (o_step)
    );
    assign o_dir = d1[DW-1];
    assign o_d1  = d1;

    // D_1 in [-2^s, 2^s - 1] <=> bits s .. DW-1 all equal (a sign extension): no two adjacent
    // bits at or above s differ. D_1 = 2^s (a full-speed move up) is the one value above.
    // vel_bad_of is this check.
    function vel_bad_of;
        input [DW-1:0] value;
        input [DW-2:0] hi_mask;
        input [DW-1:0] unit;
        begin
            vel_bad_of = (|((value[DW-1:1] ^ value[DW-2:0]) & hi_mask)) & (value != unit);
        end
    endfunction
    // The fast form: -2^s <= v <= 2^s <=> v + 2^s >= 0 and v - 2^s - 1 < 0, the signs of two
    // sums in DW+1 bits, which do not wrap for any DW-bit v (s <= DW-2).
    generate
        if (FAST_VEL_CHECK == 1) begin : g_vel_fast
            wire [DW:0] ld_d1 = {i_init[XW+DW-1], i_init[XW +: DW]};
            wire [DW:0] ld_lo = ld_d1 + {1'b0, i_ld_unit};     // D_1 + 2^s
            wire [DW:0] ld_hi = ld_d1 + {1'b1, i_ld_unit_n};   // D_1 - 2^s - 1
            assign o_vel_bad_ld = ld_lo[DW] | ~ld_hi[DW];
            if (N >= 2 && width_of(2) < DW) begin : g_offsets
                // E_lo = D_1 + 2^s and E_hi = D_1 - 2^s - 1, updated with D_1: an iteration comes
                // only while D_1 obeys the rule (the core halts otherwise) and |D_2| < 2^(W_2-1)
                // <= 2^(DW-2), so D_1 + D_2 does not wrap in DW bits nor E + D_2 in DW+1 bits,
                // and E + D_2 are the offsets of the new D_1.
                localparam integer W2 = width_of(2);
                localparam integer LSB_2 = init_lsb(2);
                wire [W2-1:0] d2 = regs[LSB_2 +: W2];
                wire [DW:0] d2_ext = {{(DW+1-W2){d2[W2-1]}}, d2};
                reg  [DW:0] r_lo, r_hi;
                wire [DW:0] it_lo = r_lo + d2_ext;
                wire [DW:0] it_hi = r_hi + d2_ext;
                always @(posedge i_clk) begin
                    if (i_reset) begin         // those of D_1 = 0: inside
                        r_lo <= {(DW+1){1'b0}};
                        r_hi <= {(DW+1){1'b1}};
                    end else if (i_load) begin
                        r_lo <= ld_lo;
                        r_hi <= ld_hi;
                    end else if (i_iter) begin
                        r_lo <= it_lo;
                        r_hi <= it_hi;
                    end
                end
                assign o_vel_bad_it = it_lo[DW] | ~it_hi[DW];
                assign o_vel_bad    = r_lo[DW] | ~r_hi[DW];
                /* verilator lint_off UNUSEDSIGNAL */ // the offsets carry the constants (the formal properties read them)
                wire unused_consts = &{1'b0, i_hi_mask, i_unit, d1_iter};
                /* verilator lint_on UNUSEDSIGNAL */
            end else begin : g_reduce
                // N = 1 (D_1 constant) or W_2 = DW (the sum may wrap: its check is that of the
                // wrapped sum, as the model's)
                assign o_vel_bad_it = vel_bad_of(d1_iter, i_hi_mask, i_unit);
                assign o_vel_bad    = vel_bad_of(d1, i_hi_mask, i_unit);
            end
        end else begin : g_vel_comb
            assign o_vel_bad    = vel_bad_of(d1, i_hi_mask, i_unit);
            assign o_vel_bad_ld = 1'b0;
            assign o_vel_bad_it = 1'b0;
            /* verilator lint_off UNUSEDSIGNAL */ // the load's constants and the sum serve the fast form only
            wire unused_ld = &{1'b0, i_ld_unit, i_ld_unit_n, d1_iter};
            /* verilator lint_on UNUSEDSIGNAL */
        end
    endgenerate

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md). DECAS_FORMAL_EXACT_AXIS: this axis is the top under
    // test (N = 1 or 2, small M_MAX) and its environment is the host's set-up (docs/algorithm.md
    // 4.6) of an arbitrary segment that obeys the velocity rule. Inside decas_core the interface
    // assumptions on i_m_onehot become asserts; the image and iteration-count assumptions are
    // dropped there (the core proves the matching iteration count itself: exactly 2^m
    // iterations between activations, DECAS_FORMAL_CORE).
`ifdef DECAS_FORMAL_EXACT_AXIS
`define DECAS_XA_ASSUME assume
`else
`define DECAS_XA_ASSUME assert
`endif
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;

    // m is one-hot (or nothing) and changes only with a load (it is the active segment's m),
    // and so do the velocity check's constants, to those given with the load.
    always @(*) if (f_past_valid) `DECAS_XA_ASSUME($onehot0(i_m_onehot));
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !$past(i_load))
        `DECAS_XA_ASSUME(i_m_onehot == $past(i_m_onehot));
    // (immediate, with registered copies: they constrain the clock the check below looks at)
    // The unit changes only at a load, to the load's; the mask is always the unit's (bits s ..
    // DW-2 set, none for a unit of 0 or 2^(DW-1)); the load's complement is its complement.
    reg          f_prev_reset = 1'b1, f_prev_load = 1'b0;
    reg [DW-1:0] f_prev_unit, f_prev_ld_unit;
    always @(posedge i_clk) begin
        f_prev_reset <= i_reset;
        f_prev_load  <= i_load;
        f_prev_unit    <= i_unit;
        f_prev_ld_unit <= i_ld_unit;
    end
    always @(*) if (f_past_valid && !f_prev_reset) begin
        if (f_prev_load) `DECAS_XA_ASSUME(i_unit == f_prev_ld_unit);
        else             `DECAS_XA_ASSUME(i_unit == f_prev_unit);
    end
    always @(*) if (f_past_valid) begin
        `DECAS_XA_ASSUME(i_hi_mask == ~(i_unit[DW-2:0] - 1'b1));
        `DECAS_XA_ASSUME(i_ld_unit_n == ~i_ld_unit);
    end
    // The check is the check of D_1 as held, from the first load on (after a reset it is 0 with
    // D_1 = 0, whatever the constants), when the load's unit was one of an s <= DW-2 (a legal
    // m gives one; a bad header faults the core at that load, which never iterates again).
    wire f_consts_ok    = $onehot(i_unit) && !i_unit[DW-1];
    wire f_ld_consts_ok = $onehot(i_ld_unit) && !i_ld_unit[DW-1];
    reg f_checked = 1'b0, f_unit_ok = 1'b0;
    always @(posedge i_clk) begin
        if (i_reset) f_checked <= 1'b0;
        else if (i_load) begin
            f_checked <= 1'b1;
            f_unit_ok <= f_ld_consts_ok;
        end
    end
    always @(*) if (f_past_valid && !i_reset) begin
        if (f_checked) begin
            assert(f_unit_ok == f_consts_ok);   // the unit is still the load's
            if (f_unit_ok || FAST_VEL_CHECK == 0) assert(o_vel_bad == vel_bad_of(d1, i_hi_mask, i_unit));
        end else assert(!o_vel_bad && regs == {(IW-XW){1'b0}});   // D_1 .. D_N as reset
        // an iteration only while D_1 obeys the rule (the core halts otherwise) and with the
        // constants of an s <= DW-2 (those of the active segment): what the fast form builds on
        if (i_iter && !i_load) `DECAS_XA_ASSUME(!o_vel_bad && f_consts_ok && (!f_checked || f_unit_ok));
    end
    generate
        if (FAST_VEL_CHECK == 1) begin : g_formal_fast
            // the load's and the iteration's checks are the check that follows them
            always @(posedge i_clk) if (f_past_valid && !$past(i_reset) && !i_reset) begin
                if ($past(i_load) && $past(f_ld_consts_ok)) assert(o_vel_bad == $past(o_vel_bad_ld));
                if ($past(i_iter && !i_load) && $past(f_checked)) assert(o_vel_bad == $past(o_vel_bad_it));
            end
            if (N >= 2 && width_of(2) < DW) begin : g_formal_offsets
                // the offsets are those of D_1 (an invariant for the induction)
                wire [DW:0] f_d1_ext = {d1[DW-1], d1};
                always @(*) if (f_past_valid && !i_reset) begin
                    if (f_checked && f_unit_ok) begin
                        assert(g_vel_fast.g_offsets.r_lo == f_d1_ext + {1'b0, i_unit});
                        assert(g_vel_fast.g_offsets.r_hi == f_d1_ext + {1'b1, ~i_unit});
                    end else if (!f_checked) begin
                        assert(g_vel_fast.g_offsets.r_lo == {(DW+1){1'b0}});
                        assert(g_vel_fast.g_offsets.r_hi == {(DW+1){1'b1}});
                    end
                end
            end
        end
    endgenerate

    // The velocity check is |D_1| > 2^s of the register as held, whatever its value, when the
    // per-segment constants match i_m_onehot (the core asserts that they do).
    reg [DW-1:0] f_unit_of_m;
    integer f_k;
    always @(*) begin
        f_unit_of_m = {DW{1'b0}};
        for (f_k = 1; f_k <= M_MAX; f_k = f_k + 1)
            if (i_m_onehot[f_k]) f_unit_of_m = {{(DW-1){1'b0}}, 1'b1} << (N * f_k + F);
    end
    wire f_constants_match = (|i_m_onehot[M_MAX:1]) && i_unit == f_unit_of_m
                             && i_hi_mask == ~(f_unit_of_m[DW-2:0] - 1'b1);
    always @(*) if (f_past_valid && f_constants_match)
        assert(o_vel_bad == ($signed(d1) > $signed(f_unit_of_m) || $signed(d1) < -$signed(f_unit_of_m)));

`ifdef DECAS_FORMAL_EXACT_AXIS
    generate
        if (N > 2) begin : g_formal_n
            $error("decas_exact_axis: the formal harness covers N = 1 and 2 only");
            decas_formal_exact_axis_n_unsupported u_illegal ();
        end
    endgenerate
    always @(*) if (!f_past_valid) assume(i_reset);

    // The segment: degree d (1..N), m (1..M_MAX), legs L1 = P1 - P0, L2 = P2 - P1 (0 if d = 1)
    // in units of 2^-F BLU; P0 enters only through X(0) = 2^(s-F) P0 + 2^(s-1), whose bits
    // below s are those of its fraction part P0 mod 2^F (f_in_p0f) and whose bits at and above
    // s are arbitrary. Wide arithmetic (QW bits, signed) never wraps for these parameters.
    localparam integer LW = M_MAX + F + 2;       // a leg, |L| <= 2^(m+F)
    localparam integer QW = XW + M_MAX + F + 4;  // X(j) - X(0), D_1(j), positions
    localparam integer JW = M_MAX + 2;           // iteration index 0 .. 2^m
    localparam integer PW = F + 1;               // P0 mod 2^F, as a non-negative signed number
    (* anyseq *) wire [3:0]           f_in_m;
    (* anyseq *) wire [3:0]           f_in_d;
    (* anyseq *) wire signed [LW-1:0] f_in_l1;
    (* anyseq *) wire signed [LW-1:0] f_in_l2;
    (* anyseq *) wire [PW-1:0]        f_in_p0f;

    reg                  f_loaded;   // a segment was loaded since reset
    reg [3:0]            f_m, f_d;
    reg signed [LW-1:0]  f_l1, f_l2;
    reg [PW-1:0]         f_p0f;      // P0 mod 2^F
    reg [XW-1:0]         f_x0;       // X(0) as loaded
    reg [JW-1:0]         f_j;        // iterations since the load
    reg signed [QW-1:0]  f_pos;      // sum of the signed steps since the load

    // 2^(N-d)m * (2^dm B(j/2^m) - 2^dm P0) = X(j) - X(0), as a function of j (section 4):
    //   d = 1: L1 j;   d = 2: 2^(m+1) L1 j + (L2 - L1) j^2
    function signed [QW-1:0] f_q;
        input [3:0] m, d;
        input signed [LW-1:0] l1, l2;
        input [JW-1:0] j;
        reg signed [QW-1:0] wl1, wl2, wj;
        begin
            wl1 = l1;
            wl2 = l2;
            wj  = $signed({{(QW-JW){1'b0}}, j});
            if (d == 4'd1) f_q = (wl1 * wj) <<< ((N - 1) * m);
            else           f_q = (((wl1 * wj) <<< (m + 1)) + (wl2 - wl1) * wj * wj) <<< ((N - 2) * m);
        end
    endfunction
    // D_2 = 2^(N-2)m * 2 (L2 - L1) for d = 2, 0 for d = 1 (constant)
    function signed [QW-1:0] f_dd;
        input [3:0] m, d;
        input signed [LW-1:0] l1, l2;
        reg signed [QW-1:0] wl1, wl2;
        begin
            wl1 = l1;
            wl2 = l2;
            if (d == 4'd1) f_dd = {QW{1'b0}};
            else           f_dd = (wl2 - wl1) <<< ((N - 2) * m + 1);
        end
    endfunction
    // floor((X(j) - X(0) + 2^(s-F) (P0 mod 2^F) + 2^(s-1)) / 2^s)
    //   = floor(B(u_j) + 1/2) - floor(P0 / 2^F): the lattice position (B in BLU)
    function signed [QW-1:0] f_lattice;
        input [3:0] m;
        input [PW-1:0] p0f;
        input signed [QW-1:0] q;
        reg signed [QW-1:0] half, frac;
        begin
            half = $signed({{(QW-1){1'b0}}, 1'b1}) <<< (N * m + F - 1);
            frac = $signed({{(QW-PW){1'b0}}, p0f}) <<< (N * m);
            f_lattice = (q + frac + half) >>> (N * m + F);
        end
    endfunction

    wire [5:0]           f_s       = N * f_m + F;                          // binary point
    wire [JW-1:0]        f_len     = {{(JW-1){1'b0}}, 1'b1} << f_m;        // 2^m
    wire signed [QW-1:0] f_q_j     = f_q(f_m, f_d, f_l1, f_l2, f_j);
    wire signed [QW-1:0] f_q_next  = f_q(f_m, f_d, f_l1, f_l2, f_j + 1'b1);
    wire signed [QW-1:0] f_d1_j    = f_q_next - f_q_j;                     // D_1(j)
    wire signed [QW-1:0] f_d2      = f_dd(f_m, f_d, f_l1, f_l2);          // D_2
    wire signed [QW-1:0] f_unit    = $signed({{(QW-1){1'b0}}, 1'b1}) <<< f_s;  // 2^s
    wire signed [QW-1:0] f_delta   = f_lattice(f_m, f_p0f, f_q_next) - f_lattice(f_m, f_p0f, f_q_j);
    wire signed [QW-1:0] f_lsum    = (f_d == 4'd1) ? f_l1 : f_l1 + f_l2;   // P_d - P_0 (2^-F BLU)
    wire signed [QW-1:0] f_p0f_q   = $signed({{(QW-PW){1'b0}}, f_p0f});
    wire signed [QW-1:0] f_half_f  = $signed({{(QW-1){1'b0}}, 1'b1}) <<< F >>> 1;  // 2^(F-1), 0 if F = 0
    // the rounded end minus the rounded start: round(P_d) - round(P_0), floor(x + 1/2) in BLU
    wire signed [QW-1:0] f_end     = ((f_p0f_q + f_lsum + f_half_f) >>> F) - ((f_p0f_q + f_half_f) >>> F);
    wire signed [QW-1:0] f_step_v  = o_step ? (o_dir ? -1 : 1) : 0;
    wire signed [QW-1:0] f_a1      = f_l1 < 0 ? -f_l1 : f_l1;
    wire signed [QW-1:0] f_a2      = f_l2 < 0 ? -f_l2 : f_l2;
    wire signed [QW-1:0] f_2m      = $signed({{(QW-1){1'b0}}, 1'b1}) <<< (f_m + F);  // 2^(m+F)
    wire [XW-1:0]        f_low     = ({{(XW-1){1'b0}}, 1'b1} << f_s) - 1'b1;

    // Values of the segment being loaded (i_init must be their set-up, section 4.6).
    wire [5:0]           f_in_s    = N * f_in_m + F;
    wire [XW-1:0]        f_in_low  = ({{(XW-1){1'b0}}, 1'b1} << f_in_s) - 1'b1;  // bits below s
    wire signed [QW-1:0] f_in_q1   = f_q(f_in_m, f_in_d, f_in_l1, f_in_l2, {{(JW-1){1'b0}}, 1'b1});
    wire signed [QW-1:0] f_in_d2   = f_dd(f_in_m, f_in_d, f_in_l1, f_in_l2);
    wire signed [QW-1:0] f_in_a1   = f_in_l1 < 0 ? -f_in_l1 : f_in_l1;
    wire signed [QW-1:0] f_in_a2   = f_in_l2 < 0 ? -f_in_l2 : f_in_l2;
    wire signed [QW-1:0] f_in_2m   = $signed({{(QW-1){1'b0}}, 1'b1}) <<< (f_in_m + F);
    always @(*) if (i_load && !i_reset) begin
        assume(f_in_m >= 1 && f_in_m <= M_MAX);
        assume(f_in_d >= 1 && f_in_d <= N);
        if (f_in_d == 4'd1) assume(f_in_l2 == 0);
        // velocity rule (sections 4.3, 4.7): d * max |P_{k+1} - P_k| <= 2^(m+F)
        assume(f_in_a1 * $signed({1'b0, f_in_d}) <= f_in_2m);
        assume(f_in_a2 * $signed({1'b0, f_in_d}) <= f_in_2m);
        // the image: X(0) = 2^(s-F) P0 + 2^(s-1), D_1(0), D_2 (mod the register widths)
        assume(f_in_p0f[PW-1] == 1'b0);  // 0 <= P0 mod 2^F < 2^F
        assume((i_init[XW-1:0] & f_in_low) == ((({{(XW-PW){1'b0}}, f_in_p0f} << (f_in_s - F))
                                               + ({{(XW-1){1'b0}}, 1'b1} << (f_in_s - 1'b1))) & f_in_low));
        assume(i_init[XW +: DW] == f_in_q1[DW-1:0]);  // D_1 is DW bits
    end
    generate
        if (N >= 2) begin : g_formal_d2_init
            always @(*) if (i_load && !i_reset) assume(i_init[init_lsb(2) +: width_of(2)] == f_in_d2[width_of(2)-1:0]);
        end
    endgenerate
    // After the load: the active segment's m on i_m_onehot and its constants on i_hi_mask and
    // i_unit; at most 2^m iterations.
    wire [DW-1:0] f_unit_dw = {{(DW-1){1'b0}}, 1'b1} << f_s;
    always @(*) if (f_loaded && !i_reset) begin
        assume(i_m_onehot == f_len[M_MAX:0]);
        assume(i_hi_mask == ~(f_unit_dw[DW-2:0] - 1'b1));
        assume(i_unit == f_unit_dw);
        if (i_iter && !i_load) assume(f_j < f_len);
    end

    always @(posedge i_clk) begin
        if (i_reset) f_loaded <= 1'b0;
        else if (i_load) begin
            f_loaded <= 1'b1;
            f_m  <= f_in_m;
            f_d  <= f_in_d;
            f_l1 <= f_in_l1;
            f_l2 <= f_in_l2;
            f_p0f <= f_in_p0f;
            f_x0 <= i_init[XW-1:0];
            f_j  <= {JW{1'b0}};
            f_pos <= {QW{1'b0}};
        end else if (i_iter && f_loaded) begin
            f_j   <= f_j + 1'b1;
            f_pos <= f_pos + f_step_v;
        end
    end

    always @(*) if (f_past_valid && f_loaded && !i_reset) begin
        // the captured segment still is what was assumed at its load
        assert(f_m >= 1 && f_m <= M_MAX && f_d >= 1 && f_d <= N);
        if (f_d == 4'd1) assert(f_l2 == 0);
        assert(f_a1 * $signed({1'b0, f_d}) <= f_2m && f_a2 * $signed({1'b0, f_d}) <= f_2m);
        assert(f_p0f[PW-1] == 1'b0);
        assert((f_x0 & f_low) == ((({{(XW-PW){1'b0}}, f_p0f} << (f_s - F))
                                   + ({{(XW-1){1'b0}}, 1'b1} << (f_s - 1'b1))) & f_low));
        assert(f_j <= f_len);
        // the registers hold the exact forward differences of the segment (mod their widths;
        // D_2 sign-extended is D_2 itself: W_2 is wide enough, section 4.5.1)
        assert(r_x == f_x0 + f_q_j[XW-1:0]);
        assert(d1 == f_d1_j[DW-1:0]);
        // the step counter is the lattice position floor(B(u_j) + 1/2) - floor(P0 / 2^F)
        // less its value at j = 0
        assert(f_pos == f_lattice(f_m, f_p0f, f_q_j) - f_lattice(f_m, f_p0f, {QW{1'b0}}));
        if (f_j < f_len) begin
            // velocity rule => |D_1| <= 2^s => the lattice position moves by at most one unit
            assert(f_d1_j <= f_unit && -f_d1_j <= f_unit);
            assert(f_delta >= -1 && f_delta <= 1);
            // and the step outputs are exactly that move (bit s of X toggles, sign of D_1)
            assert(f_step_v == f_delta);
            // the core's velocity check does not fire on a segment that obeys the rule
            assert(!o_vel_bad);
        end
        // exact landing: after the 2^m iterations the steps add up to round(P_d) - round(P_0)
        if (f_j == f_len) assert(f_pos == f_end);
    end
    generate
        if (N >= 2) begin : g_formal_d2
            wire signed [DW-1:0] f_d2_reg = $signed(regs[init_lsb(2) +: width_of(2)]);  // sign-extended
            always @(*) if (f_past_valid && f_loaded && !i_reset) assert(f_d2_reg == f_d2[DW-1:0]);
        end
    endgenerate

    always @(*) if (f_past_valid && f_loaded && !i_reset) begin
        cover(f_j == f_len && f_end != 0);                 // a segment that moves lands
        if (N >= 2) cover(f_j == f_len && f_d == 4'd2 && f_l1 != f_l2); // a curved one
    end
`endif
`undef DECAS_XA_ASSUME
`endif
endmodule

`default_nettype wire
