// decas_core_checks.vh -- the elaboration checks of the parameters both cores share (DEGREE,
// AXES, M_MAX, FRAC_BITS; docs/rtl.md, "Parameters"), included inside a generate region of
// decas_core and decas_serial_core, so that both stop on the same illegal values with the same
// messages. An illegal value instantiates a module that does not exist: a hard error in every tool.
        if (DEGREE < 1 || DEGREE > `DECAS_MAX_DEGREE) begin : g_bad_degree
            $error("decas core: DEGREE must be 1 .. DECAS_MAX_DEGREE");
            decas_illegal_parameter_DEGREE u_illegal ();
        end
        if (AXES < 1 || AXES > `DECAS_MAX_AXES) begin : g_bad_axes
            $error("decas core: AXES must be 1 .. DECAS_MAX_AXES");
            decas_illegal_parameter_AXES u_illegal ();
        end
        if (M_MAX < `DECAS_MIN_M || M_MAX > `DECAS_CORE_MAX_M) begin : g_bad_m_max
            $error("decas core: M_MAX must be DECAS_MIN_M .. DECAS_CORE_MAX_M");
            decas_illegal_parameter_M_MAX u_illegal ();
        end
        if (FRAC_BITS < 0 || FRAC_BITS > `DECAS_MAX_FRACTION_BITS) begin : g_bad_frac_bits
            $error("decas core: FRAC_BITS must be 0 .. DECAS_MAX_FRACTION_BITS");
            decas_illegal_parameter_FRAC_BITS u_illegal ();
        end
