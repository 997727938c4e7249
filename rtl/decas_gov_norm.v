// decas_gov_norm -- the feed governor's norm pipeline (docs/governor.md, sections 1 and 2).
//
// Every clock it samples the core's D_1 registers (i_d1) and the active segment's one-hot m
// (i_m_onehot); P = 1 + (AXES-1)*n clocks later o_norm holds the Euclidean norm of that sample's
// D_1 / 2^s vector, s = DEGREE*m + FRAC_BITS, in units of 2^-CF BLU, times the gain G = K^(AXES-1):
//   1. normalize (stage register 0): x_a = floor(|D_1,a| 2^CF / 2^s) mod 2^(CF+1), i.e. bits
//      s-CF .. s of |D_1,a| (|D_1,a| as an unsigned DW-bit number), the one-hot AND-OR choice
//      over the M_MAX+1 values of m (no shifter); 0 when i_m_onehot is 0.
//   2. combine the axes in order: r_0 = x_0, r_j = CORDIC(r_{j-1}, y_j), y_1 = x_1,
//      y_j = floor(x_j * GAIN_Q16_(j-1) / 2^16) (j >= 2), x_j delayed (j-1)*n clocks after
//      stage register 0 so that it meets r_{j-1} of the same sample. The constant product is
//      built inside that delay line, a few shifted copies of x_j added per clock (no
//      multiplier, and the result is the exact product).
//   3. o_norm = r_{AXES-1} (x_0 for AXES = 1).
// n = DECAS_GOV_CORDIC_STAGES, CF = DECAS_GOV_NORM_FRAC_BITS. Under the velocity rule
// (|D_1| <= 2^s) x_a <= 2^CF; the "mod 2^(CF+1)" only defines the value when the rule is broken
// (the core faults then).
//
// Parameters (as decas_core; the widths are derived):
//   DEGREE  1 .. DECAS_MAX_DEGREE: the core's DEGREE (binary point s = DEGREE*m + FRAC_BITS)
//   AXES    1 .. DECAS_MAX_AXES
//   M_MAX   DECAS_MIN_M .. DECAS_CORE_MAX_M
//   FRAC_BITS 0 .. DECAS_MAX_FRACTION_BITS: the core's FRAC_BITS (docs/algorithm.md 4.7); the
//           normalization shift is s - CF, as normalize_d1 of the model
// Derived: DW = DEGREE*M_MAX + FRAC_BITS + 2 (the core's D_1 width), NW = CF + AXES + 2 (signed width of
// the pipeline and of o_norm), P = 1 + (AXES-1)*n (latency).
`default_nettype none
`include "decas_defs.vh"

module decas_gov_norm #(
    parameter integer DEGREE = 3,   // the core's DEGREE
    parameter integer AXES   = 3,   // the core's AXES
    parameter integer M_MAX  = 20,  // the core's M_MAX
    parameter integer FRAC_BITS = 0 // the core's FRAC_BITS
) (
    input  wire                                   i_clk,
    input  wire                                   i_reset,     // synchronous: clears the pipeline
    input  wire [AXES*(DEGREE*M_MAX+FRAC_BITS+2)-1:0] i_d1,        // D_1 of axis a at [a*DW +: DW] (the core's o_d1)
    input  wire [M_MAX:0]                         i_m_onehot,  // bit m set (the core's o_m_onehot)
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+1:0] o_norm,   // registered, >= 0: G |D_1 / 2^s| 2^CF of the sample P clocks ago
    output wire [`DECAS_GOV_NORM_FRAC_BITS+AXES+1:0] o_norm_next  // the value o_norm takes at the next edge (combinational)
);
    localparam integer CF = `DECAS_GOV_NORM_FRAC_BITS;
    localparam integer NS = `DECAS_GOV_CORDIC_STAGES;
    localparam integer DW = DEGREE * M_MAX + FRAC_BITS + 2;
    localparam integer NW /*verilator public*/ = CF + AXES + 2;
    /* verilator lint_off UNUSEDPARAM */ // P, for testbenches (verilator public) and the formal checks
    localparam integer LATENCY /*verilator public*/ = 1 + (AXES - 1) * NS;
    /* verilator lint_on UNUSEDPARAM */
    localparam integer XW = CF + 1;                 // x_a: 0 .. 2^(CF+1)-1
    localparam integer GW = 20;                     // the gain constants are below 2^19

    generate
        if (DEGREE < 1 || DEGREE > `DECAS_MAX_DEGREE) begin : g_bad_degree
            $error("decas_gov_norm: DEGREE must be 1 .. DECAS_MAX_DEGREE");
            decas_illegal_parameter_DEGREE u_illegal ();
        end
        // the gains go up to K^4 (DECAS_GOV_GAIN_Q16_4): AXES <= 6
        if (AXES < 1 || AXES > `DECAS_MAX_AXES || AXES > 6) begin : g_bad_axes
            $error("decas_gov_norm: AXES must be 1 .. DECAS_MAX_AXES (and <= 6: gains K^1 .. K^4)");
            decas_illegal_parameter_AXES u_illegal ();
        end
        if (M_MAX < `DECAS_MIN_M || M_MAX > `DECAS_CORE_MAX_M) begin : g_bad_m_max
            $error("decas_gov_norm: M_MAX must be DECAS_MIN_M .. DECAS_CORE_MAX_M");
            decas_illegal_parameter_M_MAX u_illegal ();
        end
        if (FRAC_BITS < 0 || FRAC_BITS > `DECAS_MAX_FRACTION_BITS) begin : g_bad_frac_bits
            $error("decas_gov_norm: FRAC_BITS must be 0 .. DECAS_MAX_FRACTION_BITS");
            decas_illegal_parameter_FRAC_BITS u_illegal ();
        end
    endgenerate


    // ---------------------------------------------------------------- 1. normalize
    wire [AXES*XW-1:0] x_new;
    genvar a, mm, b;
    generate
        for (a = 0; a < AXES; a = a + 1) begin : g_norm
            wire [DW-1:0] d1 = i_d1[a*DW +: DW];
            wire [DW-1:0] mag = d1[DW-1] ? -d1 : d1;   // |D_1| as unsigned (-2^(DW-1) gives 2^(DW-1))
            // candidate for each m: bits s-CF .. s of |D_1| (zeros below bit 0)
            wire [XW*(M_MAX+1)-1:0] cand;
            for (mm = 0; mm <= M_MAX; mm = mm + 1) begin : g_m
                for (b = 0; b < XW; b = b + 1) begin : g_bit
                    if (DEGREE * mm + FRAC_BITS - CF + b >= 0) begin : g_in
                        assign cand[mm*XW + b] = mag[DEGREE * mm + FRAC_BITS - CF + b];
                    end else begin : g_below
                        assign cand[mm*XW + b] = 1'b0;
                    end
                end
            end
            // the one-hot AND-OR choice (the "small mux on m" of docs/rtl.md)
            reg [XW-1:0] sel;
            integer q;
            always @(*) begin
                sel = {XW{1'b0}};
                for (q = 0; q <= M_MAX; q = q + 1) sel = sel | (cand[q*XW +: XW] & {XW{i_m_onehot[q]}});
            end
            assign x_new[a*XW +: XW] = sel;
            /* verilator lint_off UNUSEDSIGNAL */ // bits above s (zero under the velocity rule) are ignored
            wire unused_mag = &{1'b0, mag};
            /* verilator lint_on UNUSEDSIGNAL */
        end
    endgenerate

    reg [AXES*XW-1:0] r_x;  // stage register 0
    always @(posedge i_clk) begin
        if (i_reset) r_x <= {(AXES*XW){1'b0}};
        else         r_x <= x_new;
    end

    // ---------------------------------------------------------------- 2. combine the axes
    // r[j]: r_j, valid 1 + j*NS clocks after the sample.
    wire signed [NW-1:0] r [0:AXES-1];
    wire signed [NW-1:0] r_next [0:AXES-1];   // the value r[j] takes at the next edge
    assign r[0] = {{(NW-XW){1'b0}}, r_x[0 +: XW]};
    assign r_next[0] = i_reset ? {NW{1'b0}} : {{(NW-XW){1'b0}}, x_new[0 +: XW]};
    genvar j, k;
`ifdef FORMAL
    wire [AXES-1:0] f_bounded;   // CORDIC j's inputs obey its bound (bit 0 unused)
    assign f_bounded[0] = 1'b1;
`endif
    generate
        for (j = 1; j < AXES; j = j + 1) begin : g_axis
            wire signed [NW-1:0] y;
            if (j == 1) begin : g_first
                assign y = {{(NW-XW){1'b0}}, r_x[XW +: XW]};
            end else begin : g_delayed
                // y_j must meet r_{j-1}: L = (j-1)*NS clocks after stage register 0. The exact
                // product x_j * GAIN is added up in the first KP of them, two shifted copies of
                // x_j per clock (the gains have at most 10 set bits; any further ones would go
                // into stage KP), then floor(product / 2^16) is delayed the remaining L - KP.
                localparam integer L = (j - 1) * NS;
                localparam integer KP = 5;
                localparam integer PW = XW + GW;    // the product
                // GAIN_Q16_(j-1) = round(K^(j-1) 2^16) (a conditional, not a function: Yosys
                // 0.23 with -defer and -chparam crashes on a function call here)
                localparam [GW-1:0] GAIN = (j == 2) ? `DECAS_GOV_GAIN_Q16_1 : (j == 3) ? `DECAS_GOV_GAIN_Q16_2
                                         : (j == 4) ? `DECAS_GOV_GAIN_Q16_3 : `DECAS_GOV_GAIN_Q16_4;
                reg [XW-1:0] d_x [1:KP];
                reg [PW-1:0] d_p [1:KP];
                for (k = 1; k <= KP; k = k + 1) begin : g_stage
                    wire [XW-1:0] x_in;
                    wire [PW-1:0] p_in;
                    if (k == 1) begin : g_head
                        assign x_in = r_x[j*XW +: XW];
                        assign p_in = {PW{1'b0}};
                    end else begin : g_chain
                        assign x_in = d_x[k - 1];
                        assign p_in = d_p[k - 1];
                    end
                    // this stage's copies x << q: the set bits q of rank 2(k-1), 2(k-1)+1 (rank:
                    // set bits below q), and in stage KP all the rest
                    reg [PW-1:0] terms;
                    integer q, rank;
                    always @(*) begin
                        terms = {PW{1'b0}};
                        rank = 0;
                        for (q = 0; q < GW; q = q + 1)
                            if (GAIN[q]) begin
                                if (rank / 2 == k - 1 || (k == KP && rank / 2 >= KP))
                                    terms = terms + ({{GW{1'b0}}, x_in} << q);
                                rank = rank + 1;
                            end
                    end
                    always @(posedge i_clk) begin
                        if (i_reset) begin
                            d_x[k] <= {XW{1'b0}};
                            d_p[k] <= {PW{1'b0}};
                        end else begin
                            d_x[k] <= x_in;
                            d_p[k] <= p_in + terms;
                        end
                    end
                end
                // floor(x_j * GAIN / 2^16) < 2^(CF+1) * K^(j-1) < 2^(NW-1)
                wire [PW+NW-1:0] prod = {{NW{1'b0}}, d_p[KP]};
                wire [NW-1:0] y_prod = {1'b0, prod[16 +: NW-1]};
                /* verilator lint_off UNUSEDSIGNAL */ // the fraction bits are dropped (floor), the bits above NW-2 are zero; the delayed x itself ends in the product
                wire unused_prod = &{1'b0, prod, d_x[KP]};
                /* verilator lint_on UNUSEDSIGNAL */
                reg [NW-1:0] d_y [KP+1:L];
                for (k = KP + 1; k <= L; k = k + 1) begin : g_delay
                    wire [NW-1:0] y_in;
                    if (k == KP + 1) begin : g_head
                        assign y_in = y_prod;
                    end else begin : g_chain
                        assign y_in = d_y[k - 1];
                    end
                    always @(posedge i_clk) begin
                        if (i_reset) d_y[k] <= {NW{1'b0}};
                        else         d_y[k] <= y_in;
                    end
                end
                assign y = d_y[L];
            end
            decas_gov_cordic #(.W(NW), .STAGES(NS)) u_cordic (
                .i_clk  (i_clk),
                .i_reset(i_reset),
                .i_x    (r[j - 1]),
                .i_y    (y),
                .o_x    (r[j]),
                .o_x_next(r_next[j])
`ifdef FORMAL
                ,
                .f_bounded(f_bounded[j])
`endif
            );
        end
    endgenerate
    assign o_norm      = r[AXES - 1];
    assign o_norm_next = r_next[AXES - 1];

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md): the norm is never negative. For AXES <= 2 this is
    // proved inside the governor jobs (the one CORDIC's inputs obey its bound, whose stage
    // invariants then hold); for more axes the later CORDICs' inputs are not bounded by a
    // property here, so it is not asserted (the CORDICs' interface rule i_x >= 0 is).
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
`ifdef DECAS_FORMAL_GOV_NORM
    always @(*) if (!f_past_valid) assume(i_reset);
`endif
    // o_norm_next is the value o_norm takes (the governor computes its products from it)
    always @(posedge i_clk) if (f_past_valid) assert(o_norm == $past(o_norm_next));
    generate
        if (AXES <= 2) begin : g_formal_sign
            always @(*) if (f_past_valid) assert(!o_norm[NW-1]);
        end
        if (AXES == 2) begin : g_formal_bounded
            // x_0, x_1 < 2^(CF+1) = 2^(NW-3): the CORDIC's input bound, now and in its stages
            always @(*) if (f_past_valid) assert(f_bounded[1]);
        end
    endgenerate
`endif
endmodule

`default_nettype wire
