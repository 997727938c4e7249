// decas_load_buffer -- shadow buffer of the segment image (docs/algorithm.md section 6).
//
// A shift register of WORDS words of WORD_BITS bits (DECAS_LOAD_WORD_BITS, 32). Each accepted
// word enters at the top and everything moves down one word, so after WORDS accepted words the
// first word of the image (the header) sits in o_image[WORD_BITS-1:0] and word i of the image in
// o_image[WORD_BITS*i +: WORD_BITS]. After the last word the image is pending (o_pending = 1)
// and no further word is accepted (o_ready = 0) until i_take (the core activates the image,
// transferring it in parallel into its working registers).
//
// Parameters:
//   WORDS      words per segment image, header included (>= 2)
//   WORD_BITS  bits of one word (the core passes DECAS_LOAD_WORD_BITS; >= 1)
`default_nettype none
`include "decas_defs.vh"

module decas_load_buffer #(
    parameter integer WORDS     = 2,                      // words of one image, header included
    parameter integer WORD_BITS = `DECAS_LOAD_WORD_BITS   // bits of one word
) (
    input  wire                       i_clk,
    input  wire                       i_reset,    // synchronous: empties the buffer
    input  wire                       i_valid,    // a word is offered
    output wire                       o_ready,    // the buffer takes words (no complete image pending)
    input  wire [WORD_BITS-1:0]       i_data,     // the offered word
    input  wire                       i_take,     // the pending image is taken at this edge
    output reg                        o_pending,  // a complete image is held
    output wire [WORD_BITS*WORDS-1:0] o_image     // the image, word i at [WORD_BITS*i +: WORD_BITS]
);
    generate
        if (WORDS < 2) begin : g_bad_words
            $error("decas_load_buffer: WORDS must be >= 2");
            decas_illegal_parameter_load_buffer_words u_illegal ();
        end
        if (WORD_BITS < 1) begin : g_bad_word_bits
            $error("decas_load_buffer: WORD_BITS must be >= 1");
            decas_illegal_parameter_load_buffer_word_bits u_illegal ();
        end
    endgenerate

    localparam integer WB = WORD_BITS;
    localparam integer IB = 32;               // width of a Verilog integer (comparison with WORDS)
    localparam integer CW = $clog2(WORDS);    // enough bits to count 0 .. WORDS-1

    reg [WB*WORDS-1:0] r_image;
    reg [CW-1:0]       r_count;  // words of the image received so far

    // During reset nothing is accepted (the handshake says so).
    assign o_ready = ~o_pending & ~i_reset;
    assign o_image = r_image;

    wire accept = i_valid & o_ready;
    wire last_word = ({{(IB-CW){1'b0}}, r_count} == WORDS - 1);  // the image's last word

    integer w;
    always @(posedge i_clk) begin
        if (i_reset) begin
            for (w = 0; w < WORDS; w = w + 1) r_image[WB*w +: WB] <= {WB{1'b0}};
            r_count   <= {CW{1'b0}};
            o_pending <= 1'b0;
        end else begin
            if (accept) begin
                r_image <= {i_data, r_image[WB*WORDS-1:WB]};
                if (last_word) begin
                    r_count   <= {CW{1'b0}};
                    o_pending <= 1'b1;
                end else begin
                    r_count <= r_count + 1'b1;
                end
            end else if (i_take) begin
                o_pending <= 1'b0;
            end
        end
    end
endmodule

`default_nettype wire
