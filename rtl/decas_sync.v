// decas_sync -- a two-flip-flop synchronizer for an asynchronous input pin (docs/card.md,
// "Card top").
//
// o_q follows i_d two rising edges of i_clk later; the first flip-flop may go metastable and has
// a whole clock to settle. One bit: the pins it serves (e-stop) are independent levels, so no
// bus is synchronized as a whole here.
//
// Parameters:
//   RESET_VALUE  0 or 1: what both flip-flops hold after i_reset (the inactive level of the pin)
`default_nettype none

module decas_sync #(
    parameter integer RESET_VALUE = 0  // 0 or 1: the value after reset
) (
    input  wire i_clk,
    input  wire i_reset,  // synchronous: both flip-flops to RESET_VALUE
    input  wire i_d,      // the asynchronous pin
    output wire o_q       // i_d, two clocks later
);
    generate
        if (RESET_VALUE != 0 && RESET_VALUE != 1) begin : g_bad_reset_value
            $error("decas_sync: RESET_VALUE must be 0 or 1");
            decas_illegal_parameter_sync_RESET_VALUE u_illegal ();
        end
    endgenerate

    localparam [0:0] RV = RESET_VALUE[0:0];
    reg [1:0] r_sync;
    always @(posedge i_clk) begin
        if (i_reset) r_sync <= {RV, RV};
        else         r_sync <= {r_sync[0], i_d};
    end
    assign o_q = r_sync[1];
endmodule

`default_nettype wire
