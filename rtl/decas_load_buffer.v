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
`ifdef FORMAL
    ,
    output wire [$clog2(WORDS)-1:0]   f_count     // formal only: words of the image received so far
`endif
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

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md). With DECAS_FORMAL_LOAD_BUFFER this module is the top
    // under test: its input assumptions are `assume`s; inside decas_core they are `assert`s
    // (the core must drive the buffer that way).
`ifdef DECAS_FORMAL_LOAD_BUFFER
`define DECAS_LB_ASSUME assume
`else
`define DECAS_LB_ASSUME assert
`endif
    assign f_count = r_count;

    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;

`ifdef DECAS_FORMAL_LOAD_BUFFER
    always @(*) if (!f_past_valid) assume(i_reset);
`endif
    // The image is taken only while one is pending.
    always @(*) `DECAS_LB_ASSUME(!i_take || o_pending);

    // f_words: words of the current image accepted since reset or the last take (0 .. WORDS).
    reg [CW:0] f_words;
    always @(posedge i_clk) begin
        if (i_reset)     f_words <= {(CW+1){1'b0}};
        else if (accept) f_words <= f_words + 1'b1;
        else if (i_take) f_words <= {(CW+1){1'b0}};
    end

    always @(*) begin
        // ready and pending exclusive; ready low in reset
        assert(!(o_ready && o_pending));
        if (i_reset) assert(!o_ready);
        // a word is accepted only with valid && ready (accept is that), never with a take
        assert(!(accept && i_take));
        if (f_past_valid) begin
            // word counter in range and equal to the words accepted
            assert(r_count <= WORDS - 1);
            assert(f_words <= WORDS);
            assert(o_pending == (f_words == WORDS));
            if (o_pending) assert(r_count == {CW{1'b0}});
            else           assert({1'b0, r_count} == f_words);
        end
    end

    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        // the image moves only when a word is accepted (valid && ready at that edge)
        if (!$past(i_valid && o_ready)) assert(r_image == $past(r_image));
        else                            assert(r_image == {$past(i_data), $past(r_image[WB*WORDS-1:WB])});
        // the counter moves only on an accepted word
        if (!$past(i_valid && o_ready)) assert(r_count == $past(r_count));
        // a pending image stays, unchanged, until it is taken
        if ($past(o_pending) && !$past(i_take)) assert(o_pending);
        // pending rises only with the image's last word
        if (!$past(o_pending) && o_pending) assert($past(accept) && $past(f_words) == WORDS - 1);
    end

    // No word is lost, duplicated or reordered: an arbitrary word position f_idx of the image
    // is followed from its acceptance; while the image fills it sits WORDS - f_words words
    // above its final place, and when the image is pending it is word f_idx of o_image.
    (* anyconst *) wire [CW-1:0] f_idx;
    reg [WB-1:0] f_word;   // the word accepted at position f_idx
    reg          f_have;   // it has been accepted (for the current image)
    always @(*) assume({1'b0, f_idx} < WORDS);
    always @(posedge i_clk) begin
        if (i_reset) f_have <= 1'b0;
        else if (accept && f_words == {1'b0, f_idx}) begin
            f_have <= 1'b1;
            f_word <= i_data;
        end else if (i_take) f_have <= 1'b0;
    end
    wire [CW:0] f_pos = WORDS[CW:0] - f_words + {1'b0, f_idx};  // where word f_idx sits now
    always @(*) if (f_past_valid) begin
        assert(f_have == (f_words > {1'b0, f_idx}));
        if (f_have) assert(r_image[WB*f_pos +: WB] == f_word);
        if (o_pending) assert(o_image[WB*f_idx +: WB] == f_word);
    end

    // Covers: an image completes; a second image completes after a take.
    reg [1:0] f_images;
    always @(posedge i_clk)
        if (i_reset) f_images <= 2'd0;
        else if (accept && f_words == WORDS - 1 && f_images != 2'd3) f_images <= f_images + 2'd1;
    always @(*) if (f_past_valid) begin
        cover(o_pending);
        cover(o_pending && f_images == 2'd2);
    end
`undef DECAS_LB_ASSUME
`endif
endmodule

`default_nettype wire
