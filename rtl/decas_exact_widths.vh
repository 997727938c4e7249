// decas_exact_widths.vh -- the exact mode's register widths (docs/algorithm.md 4.5, 4.5.1),
// included inside the body of a core module (decas_core, decas_serial_core) so that both derive
// the same widths from one text. The including module defines the parameters DEGREE, M_MAX and
// FRAC_BITS and the localparam S = DEGREE*M_MAX + FRAC_BITS before the include; this file
// defines the functions exact_bound_log2, exact_diff_width, exact_diff_widths and the
// localparam EXACT_DIFF_WIDTHS (W_t of D_t at [16*(t-1) +: 16], t = 1 .. DEGREE).
    // Exact mode, D_t for t >= 2 (docs/algorithm.md 4.5.1): floor(log2 R_t) of the bound
    // R_t = 2^((N-t+1)M + t-1) * (N-1)!/(N-t)! * (1 + (t-1) 2^(1-M))^(N-t) on |D_t|, N = DEGREE,
    // M = M_MAX, as mant * 2^e with mant < 2^32 rounded upwards at every step. Same computation
    // as decas::CoreConfig::diff_width (model/kernel/src/core_config.cpp).
    function integer exact_bound_log2;  // t = reg_index
        input integer reg_index;
        reg [63:0] mant;
        integer e, i, k;
        begin
            mant = 64'd1;
            e = (DEGREE - reg_index + 1) * M_MAX + reg_index - 1;
            for (i = 1; i < DEGREE; i = i + 1) begin
                if (i >= DEGREE - reg_index + 1) mant = mant * i[7:0];
                for (k = 0; k < 8; k = k + 1)
                    if (mant >= 64'h1_0000_0000) begin mant = (mant + 64'd1) >> 1; e = e + 1; end
            end
            for (i = 0; i < DEGREE - reg_index; i = i + 1) begin
                mant = mant * ((64'd1 << (M_MAX - 1)) + {32'd0, reg_index[31:0]} - 64'd1);
                e = e - (M_MAX - 1);
                for (k = 0; k < 32; k = k + 1)
                    if (mant >= 64'h1_0000_0000) begin mant = (mant + 64'd1) >> 1; e = e + 1; end
            end
            for (k = 1; k < 32; k = k + 1) if (mant >= (64'd1 << k)) e = e + 1;
            exact_bound_log2 = e;
        end
    endfunction
    // W_t: D_1 is S+2 bits; D_t the bound's width floor(log2 R_t) + FRAC_BITS + 2 (the legs,
    // and so every D_t, are 2^F times those of whole-BLU points, 4.7), capped at W_{t-1}.
    function integer exact_diff_width;  // t = reg_index
        input integer reg_index;
        integer k;
        begin
            exact_diff_width = S + 2;
            // Illegal parameters stop elaboration below; do not spend minutes (Yosys evaluates
            // these functions slowly) on widths that are never used.
            if (DEGREE >= 1 && DEGREE <= `DECAS_MAX_DEGREE && M_MAX >= `DECAS_MIN_M && M_MAX <= `DECAS_CORE_MAX_M
                && FRAC_BITS >= 0 && FRAC_BITS <= `DECAS_MAX_FRACTION_BITS)
                for (k = 2; k <= reg_index; k = k + 1)
                    if (exact_bound_log2(k) + FRAC_BITS + 2 < exact_diff_width)
                        exact_diff_width = exact_bound_log2(k) + FRAC_BITS + 2;
        end
    endfunction
    // W_t at [16*(t-1) +: 16], t = 1 .. n (n = DEGREE), for decas_exact_axis
    function [16*DEGREE-1:0] exact_diff_widths;
        input integer n;
        integer k;
        /* verilator lint_off UNUSEDSIGNAL */ // a width is at most S+2 <= 468: 16 bits suffice
        integer w;
        /* verilator lint_on UNUSEDSIGNAL */
        begin
            exact_diff_widths = {(16*DEGREE){1'b0}};
            for (k = 1; k <= n; k = k + 1) begin
                w = exact_diff_width(k);
                exact_diff_widths[16*(k-1) +: 16] = w[15:0];
            end
        end
    endfunction
    // The widths, computed once: the layout functions below read this table, because
    // re-evaluating the bounds at every generate site took Verilator and Yosys minutes at
    // DEGREE 15.
    localparam [16*DEGREE-1:0] EXACT_DIFF_WIDTHS = exact_diff_widths(DEGREE);
