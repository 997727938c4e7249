// decas_gov_widths.vh -- the widths of a segment's length L and of the stop ahead's sums of
// lengths (docs/governor.md 3.3), included inside the body of the modules that carry them
// (decas_governor, decas_gov_stop, decas_ahead_length) so that all three derive them from one
// text, as decas::governor::GovernorConfig::length_width and ahead_width do in the model. The
// including module defines the parameters AXES and M_MAX (the governor's) before the include.
    localparam integer LW = M_MAX + `DECAS_GOV_NORM_FRAC_BITS + AXES + 1;  // L < 2^M_MAX * c_max, c_max < 2^(CF+AXES+1)
    localparam integer RW = LW + `DECAS_GOV_STOP_AHEAD_LOG2;               // lengths still to go (mod 2^RW)
