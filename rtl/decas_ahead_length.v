// decas_ahead_length -- the running sum of the lengths L of the whole segments committed to the
// card's queue (docs/governor.md 3.3, docs/card.md "Underrun"), for the governor's stop ahead of
// an underrun (which subtracts the L of the segments it activates).
//
// Watches the command unit's writes into the queue. Words 7 and 8 of a profile (port 1) are its
// L (low word first); the segment is whole once its image's last word (port 0, "last") is
// written, and its L then counts among the staged entries; when the PUSH commits, the staged
// L join the sum (o_ahead grows at the commit edge, modulo 2^RW). A discard forgets the staged
// ones and returns to the state of the last commit (a segment may span PUSH frames). i_flush
// (the card's latch: the queue is flushed) clears everything. A commit and a write never come
// in one clock (the commit follows the frame's CRC bytes).
//
// Parameters: AXES, M_MAX as the governor's (LW = M_MAX + CF + AXES + 1 bits of L, RW =
// LW + DECAS_GOV_STOP_AHEAD_LOG2 bits of the sum).
`default_nettype none
`include "decas_defs.vh"

module decas_ahead_length #(
    parameter integer AXES  = 3,
    parameter integer M_MAX = 20
) (
    input  wire        i_clk,
    input  wire        i_reset,
    input  wire        i_flush,
    // the command unit's writes (decas_card_cmd -> decas_segment_queue)
    input  wire        i_wr_valid,
    input  wire        i_wr_port,   // 1: a profile word, 0: an image word
    input  wire [31:0] i_wr_word,
    input  wire        i_wr_last,
    input  wire        i_commit,
    input  wire        i_discard,
    output wire [M_MAX+`DECAS_GOV_NORM_FRAC_BITS+AXES+`DECAS_GOV_STOP_AHEAD_LOG2:0] o_ahead
);
`include "decas_gov_widths.vh"   // LW, RW
    localparam [3:0] LOW_WORD = `DECAS_GOV_PROFILE_LEN_WORD;   // L in profile words LOW_WORD (low) and LOW_WORD + 1 (high)

    generate
        if (`DECAS_GOV_PROFILE_WORDS != 9 || LW > 64) begin : g_bad_layout
            $error("decas_ahead_length: the profile layout of docs/governor.md 4 does not fit");
            decas_illegal_ahead_length_layout u_illegal ();
        end
    endgenerate

    reg [RW-1:0] r_ahead;
    // the profile word count, its low word of L and the last profile's L: staged (this PUSH)
    // and as the last commit left them
    reg [3:0]    r_count, r_count_committed;
    reg [31:0]   r_low, r_low_committed;
    reg [LW-1:0] r_len, r_len_committed;
    reg [RW-1:0] r_staged;   // L of the segments made whole by this PUSH's staged entries

    wire         wr_profile = i_wr_valid & i_wr_port;
    wire         wr_whole   = i_wr_valid & ~i_wr_port & i_wr_last;   // an image's last word
    /* verilator lint_off UNUSEDSIGNAL */ // the words' bits above L's LW are ignored, as the governor ignores them
    wire [63:0]  wr_len64   = {i_wr_word, r_low};
    /* verilator lint_on UNUSEDSIGNAL */

    always @(posedge i_clk) begin
        if (i_reset || i_flush) begin
            r_ahead <= {RW{1'b0}};
            r_count <= 4'd0;   r_count_committed <= 4'd0;
            r_low   <= 32'd0;  r_low_committed   <= 32'd0;
            r_len   <= {LW{1'b0}}; r_len_committed <= {LW{1'b0}};
            r_staged <= {RW{1'b0}};
        end else if (i_commit) begin
            r_ahead           <= r_ahead + r_staged;
            r_count_committed <= r_count;
            r_low_committed   <= r_low;
            r_len_committed   <= r_len;
            r_staged          <= {RW{1'b0}};
        end else if (i_discard) begin
            r_count  <= r_count_committed;
            r_low    <= r_low_committed;
            r_len    <= r_len_committed;
            r_staged <= {RW{1'b0}};
        end else if (wr_profile) begin
            if (r_count == LOW_WORD) r_low <= i_wr_word;
            if (r_count == LOW_WORD + 4'd1) r_len <= wr_len64[LW-1:0];
            r_count <= i_wr_last ? 4'd0 : (&r_count ? r_count : r_count + 4'd1);
        end else if (wr_whole) begin
            r_staged <= r_staged + {{(RW-LW){1'b0}}, r_len};
        end
    end
    assign o_ahead = r_ahead;
endmodule

`default_nettype wire
