// decas_serial_ram -- simple dual-port RAM of the serial core's registers (docs/rtl.md,
// "Serial datapath"): one write port, one read port with a registered output (read at the edge,
// data valid in the clock after it), written so that Yosys maps it to iCE40 block RAM
// (SB_RAM40_4K, 256 x 16 each) and Verilator simulates the same behaviour. A read of the address
// written at the same edge returns the old word; decas_serial_core never does that.
//
// Parameters:
//   WIDTH  bits of one word (>= 1)
//   DEPTH  words (>= 2)
//   AW     address bits, $clog2(DEPTH) (>= 1)
`default_nettype none

module decas_serial_ram #(
    parameter integer WIDTH = 32,   // bits of one word
    parameter integer DEPTH = 8,    // words
    parameter integer AW    = 3     // address bits, $clog2(DEPTH)
) (
    input  wire             i_clk,
    input  wire             i_we,       // write i_wdata to i_waddr at this edge
    input  wire [AW-1:0]    i_waddr,
    input  wire [WIDTH-1:0] i_wdata,
    input  wire [AW-1:0]    i_raddr,    // read at this edge ...
    output reg  [WIDTH-1:0] o_rdata     // ... valid after it
);
    generate
        if (WIDTH < 1 || DEPTH < 2 || AW != $clog2(DEPTH)) begin : g_bad_params
            $error("decas_serial_ram: WIDTH >= 1, DEPTH >= 2, AW = $clog2(DEPTH)");
            decas_illegal_parameter_serial_ram u_illegal ();
        end
    endgenerate

    reg [WIDTH-1:0] r_mem [0:DEPTH-1];

    always @(posedge i_clk) begin
        if (i_we) r_mem[i_waddr] <= i_wdata;
        o_rdata <= r_mem[i_raddr];
    end
endmodule

`default_nettype wire
