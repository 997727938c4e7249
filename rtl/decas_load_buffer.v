// decas_load_buffer -- shadow buffer of the segment image (docs/algorithm.md section 6).
//
// A shift register of WORDS words of WORD_BITS bits (DECAS_LOAD_WORD_BITS, 32). Each accepted
// word enters at the top and everything moves down one word, so after WORDS accepted words the
// first word of the image (the header) sits in o_image[WORD_BITS-1:0] and word i of the image in
// o_image[WORD_BITS*i +: WORD_BITS]. After the last word the image is pending (o_pending = 1)
// and no further word is accepted (o_ready = 0) until i_take (the core activates the image,
// transferring it in parallel into its working registers).
//
// Framing (docs/rtl.md, "Load port framing"): the host marks the last word of every image with
// i_last. A frame whose marker comes early (a word was dropped) or late (a word was added) is
// rejected: o_error pulses for one clock, nothing becomes pending, and the buffer resynchronises
// -- after an early marker the next word starts a new image; after a missing marker the words
// up to and including the next marked one are discarded (they are the rest of the bad frame).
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
    input  wire                       i_last,     // the offered word is the last of its image
    input  wire                       i_take,     // the pending image is taken at this edge
    output reg                        o_pending,  // a complete image is held
    output wire [WORD_BITS*WORDS-1:0] o_image,    // the image, word i at [WORD_BITS*i +: WORD_BITS]
    output reg                        o_error,    // registered pulse: a frame was rejected at the last edge
    output wire                       o_shift     // the image moves down one word at this edge (an accepted word of a frame)
`ifdef FORMAL
    ,
    output wire [$clog2(WORDS)-1:0]   f_count,    // formal only: words of the image received so far
    output wire                       f_skip      // formal only: skipping the rest of a rejected frame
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
    reg                r_skip;   // discarding the rest of an over-long frame (up to its marker)

    // During reset nothing is accepted (the handshake says so).
    assign o_ready = ~o_pending & ~i_reset;
    assign o_image = r_image;

    wire accept = i_valid & o_ready;
    wire last_word = ({{(IB-CW){1'b0}}, r_count} == WORDS - 1);  // the image's last word

    // The outcomes of an accepted word (r_skip: the word belongs to a rejected frame).
    wire take_word = accept & ~r_skip & ~i_last & ~last_word;  // a word inside the image
    wire complete  = accept & ~r_skip &  i_last &  last_word;  // the image's last word, marked
    wire bad_frame = accept & ~r_skip & (i_last ^ last_word);  // marker early or missing
    // The image moves exactly then: word i+1 becomes word i (the core keeps decodes of the
    // header that word 1 holds, docs/rtl.md "Exact mode: the velocity check").
    assign o_shift = accept & ~r_skip;

    integer w;
    always @(posedge i_clk) begin
        if (i_reset) begin
            for (w = 0; w < WORDS; w = w + 1) r_image[WB*w +: WB] <= {WB{1'b0}};
            r_count   <= {CW{1'b0}};
            r_skip    <= 1'b0;
            o_pending <= 1'b0;
            o_error   <= 1'b0;
        end else begin
            o_error <= bad_frame;
            // Words of a rejected frame need not be cleared: the next WORDS accepted words
            // replace the whole shift register before the next image is pending.
            if (o_shift) r_image <= {i_data, r_image[WB*WORDS-1:WB]};
            if (take_word) r_count <= r_count + 1'b1;
            if (complete | bad_frame) r_count <= {CW{1'b0}};
            if (bad_frame & ~i_last) r_skip <= 1'b1;        // marker missing: skip up to it
            if (accept & r_skip & i_last) r_skip <= 1'b0;   // the end of the bad frame
            if (complete) o_pending <= 1'b1;
            else if (i_take) o_pending <= 1'b0;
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
    assign f_skip  = r_skip;

    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;

`ifdef DECAS_FORMAL_LOAD_BUFFER
    always @(*) if (!f_past_valid) assume(i_reset);
`endif
    // The image is taken only while one is pending.
    always @(*) `DECAS_LB_ASSUME(!i_take || o_pending);

    // f_words: words of the current image accepted since reset, the last take or the last
    // rejected frame (0 .. WORDS); words skipped as the rest of a rejected frame do not count.
    reg [CW:0] f_words;
    always @(posedge i_clk) begin
        if (i_reset)                   f_words <= {(CW+1){1'b0}};
        else if (bad_frame)            f_words <= {(CW+1){1'b0}};
        else if (take_word | complete) f_words <= f_words + 1'b1;
        else if (i_take)               f_words <= {(CW+1){1'b0}};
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
            // skipping the rest of a rejected frame: nothing of it is counted or pending
            if (r_skip) assert(r_count == {CW{1'b0}} && !o_pending);
            // exactly one outcome per accepted word
            assert(!(take_word && complete) && !(take_word && bad_frame) && !(complete && bad_frame));
        end
    end

    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        // the image moves only when a word of a frame is accepted (valid && ready, not skipped)
        if (!$past(i_valid && o_ready && !r_skip)) assert(r_image == $past(r_image));
        else                            assert(r_image == {$past(i_data), $past(r_image[WB*WORDS-1:WB])});
        // the counter moves only on an accepted word
        if (!$past(i_valid && o_ready)) assert(r_count == $past(r_count));
        // a pending image stays, unchanged, until it is taken
        if ($past(o_pending) && !$past(i_take)) assert(o_pending);
        // pending rises only with the image's last word, carrying the marker
        if (!$past(o_pending) && o_pending) assert($past(accept && i_last) && $past(f_words) == WORDS - 1);
        // a frame is rejected exactly when the marker and the word count disagree
        assert(o_error == $past(accept && !r_skip && (i_last != (f_words == WORDS - 1))));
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
        else if ((take_word | complete) && f_words == {1'b0, f_idx}) begin
            f_have <= 1'b1;
            f_word <= i_data;
        end else if (i_take | bad_frame) f_have <= 1'b0;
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
        else if (complete && f_images != 2'd3) f_images <= f_images + 2'd1;
    // f_rejected: a frame was rejected since reset (to cover resynchronisation)
    reg f_rejected;
    always @(posedge i_clk)
        if (i_reset) f_rejected <= 1'b0;
        else if (bad_frame) f_rejected <= 1'b1;
    always @(*) if (f_past_valid) begin
        cover(o_pending);
        cover(o_pending && f_images == 2'd2);
        cover(o_pending && f_rejected && !r_skip);   // an image completes after a rejected frame
        cover(r_skip && f_rejected);                 // an over-long frame is being skipped
    end
`undef DECAS_LB_ASSUME
`endif
endmodule

`default_nettype wire
