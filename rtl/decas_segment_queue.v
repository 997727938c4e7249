// decas_segment_queue -- the motion card's segment queue (docs/card.md, "Segment queue").
//
// A FIFO of load words between the host link and decas_governed_core. An entry is one
// DECAS_LOAD_WORD_BITS word, its port (0: the core's image port i_ld_*, 1: the governor's
// profile port i_gv_*) and "last" (the word ends its frame on that port).
//
// Write side, staged: the link learns that a push is good only from the CRC at its end, so the
// words of a push are written as "staged" entries behind the committed ones, invisible to the
// read side, and i_commit makes all of them visible at once, or i_discard drops them. A write
// (i_wr_valid) is performed when there is room (o_wr_room: o_free > 0); a write without room is
// refused and sets the sticky o_wr_overflow (the command unit checks the free space before it
// stages a push, so this is a safety net). i_commit and i_discard act on the staged entries
// including a write in the same clock. Priority: i_reset, i_flush, i_discard, i_commit.
//
// Read side: the head entry goes out on its port's valid/ready stream (the other port's valid
// is low). The head sits in the RAM's own read register, which is fetched again at the edge
// where the head is taken, so a consumer that is always ready gets one word per clock for as
// long as committed words remain (no idle clock between words or frames). A commit into an
// empty queue shows its first word in the next clock; only when every one of its entries was
// written in the commit clock itself (so the RAM cannot return it yet) one clock later.
// o_ld_data/o_gv_data show the read register also while their valid is low (the last word
// read, or the power-up value).
//
// i_flush (pulse; e-stop, abort) empties the committed and the staged entries at the edge.
// i_reset does the same and clears o_wr_overflow; neither touches the RAM array (no reset, so
// that Yosys maps it to iCE40 block RAM: one write port, one synchronous read port).
//
// Counts (DEPTH_LOG2+1 bits): o_level committed entries not yet taken (the head included),
// o_staged staged entries, o_free = 2^DEPTH_LOG2 - o_level - o_staged, o_frames complete
// committed frames on port 0 (segment images) not yet taken to their last word.
//
// Parameters:
//   DEPTH_LOG2  2 .. 14: the queue holds 2^DEPTH_LOG2 entries (2 and 3 are for the formal job;
//               an iCE40 block RAM holds 512 entries of 8 bits, see docs/card.md)
`default_nettype none
`include "decas_defs.vh"

module decas_segment_queue #(
    parameter integer DEPTH_LOG2 = 9  // entries = 2^DEPTH_LOG2 (2..14)
) (
    input  wire                             i_clk,
    input  wire                             i_reset,      // synchronous: empty, overflow cleared
    // Write side (staged).
    input  wire                             i_wr_valid,   // write this entry behind the staged ones (if o_wr_room)
    input  wire [`DECAS_LOAD_WORD_BITS-1:0] i_wr_word,
    input  wire                             i_wr_port,    // 0: image port (o_ld_*), 1: profile port (o_gv_*)
    input  wire                             i_wr_last,    // the word ends its frame on that port
    input  wire                             i_commit,     // pulse: the staged entries become visible
    input  wire                             i_discard,    // pulse: the staged entries are dropped
    input  wire                             i_flush,      // pulse: empty the queue (committed and staged)
    output wire                             o_wr_room,    // a write in this clock is performed
    output reg                              o_wr_overflow,// sticky: a write was refused (no room)
    output wire [DEPTH_LOG2:0]              o_level,      // committed entries not yet taken
    output wire [DEPTH_LOG2:0]              o_free,       // entries free for staging
    output wire [DEPTH_LOG2:0]              o_staged,     // staged entries
    output wire [DEPTH_LOG2:0]              o_frames,     // complete committed port-0 frames not yet taken
    // Read side: the core's image port ...
    output wire                             o_ld_valid,
    input  wire                             i_ld_ready,
    output wire [`DECAS_LOAD_WORD_BITS-1:0] o_ld_data,
    output wire                             o_ld_last,
    // ... and the governor's profile port.
    output wire                             o_gv_valid,
    input  wire                             i_gv_ready,
    output wire [`DECAS_LOAD_WORD_BITS-1:0] o_gv_data,
    output wire                             o_gv_last
);
    generate
        if (DEPTH_LOG2 < 2 || DEPTH_LOG2 > 14) begin : g_bad_depth_log2
            $error("decas_segment_queue: DEPTH_LOG2 must be 2 .. 14");
            decas_illegal_parameter_segment_queue_depth_log2 u_illegal ();
        end
    endgenerate

    localparam integer WB = `DECAS_LOAD_WORD_BITS;
    localparam integer EW = WB + 2;  // entry: {last, port, word}
    localparam integer CW = DEPTH_LOG2 + 1;
    localparam [CW-1:0] DEPTH = {1'b1, {DEPTH_LOG2{1'b0}}};

    reg [EW-1:0] r_mem [0:(1 << DEPTH_LOG2)-1];
    reg [EW-1:0] r_head;                 // the RAM's read register: the head entry when r_head_valid

    reg                  r_head_valid;
    reg [DEPTH_LOG2-1:0] r_wr_ptr;       // address of the first staged entry (after the committed ones)
    reg [DEPTH_LOG2-1:0] r_rd_ptr;       // address of the next committed entry to fetch into r_head
    reg [CW-1:0]         r_level;        // committed, not taken (r_head included)
    reg [CW-1:0]         r_staged;
    reg [CW-1:0]         r_frames;       // complete committed port-0 frames, not taken to their last word
    reg [CW-1:0]         r_staged_frames;// port-0 "last" entries among the staged ones

    wire head_port = r_head[WB];
    wire head_last = r_head[WB+1];

    // Committed entries still in the RAM (not yet in r_head).
    wire [CW-1:0] unread = r_level - {{DEPTH_LOG2{1'b0}}, r_head_valid};
    assign o_free    = DEPTH - r_level - r_staged;
    assign o_wr_room = o_free != {CW{1'b0}};

    wire flush      = i_reset || i_flush;
    wire write      = i_wr_valid && o_wr_room && !flush;
    wire commit     = i_commit && !i_discard && !flush;
    wire take       = r_head_valid && (head_port ? i_gv_ready : i_ld_ready) && !flush;
    // The staged entries and port-0 frame ends after this clock's write.
    wire [CW-1:0] staged_now = r_staged + {{DEPTH_LOG2{1'b0}}, write};
    wire [CW-1:0] staged_frames_now = r_staged_frames + {{DEPTH_LOG2{1'b0}}, write && !i_wr_port && i_wr_last};
    // Fetch the next committed entry when r_head is free at this edge. On a commit into an empty
    // RAM region the first staged entry is at r_rd_ptr (== r_wr_ptr); it may be fetched at the
    // commit edge when it was written in an earlier clock (r_staged != 0): a write in this clock
    // goes to r_wr_ptr + r_staged, never to the address read.
    wire fetch = (!r_head_valid || take) && !flush
                 && (unread != {CW{1'b0}} || (commit && r_staged != {CW{1'b0}}));

    always @(posedge i_clk) begin
        if (write) r_mem[r_wr_ptr + r_staged[DEPTH_LOG2-1:0]] <= {i_wr_last, i_wr_port, i_wr_word};
        if (fetch) r_head <= r_mem[r_rd_ptr];
    end

    always @(posedge i_clk) begin
        if (flush) begin
            r_head_valid    <= 1'b0;
            r_wr_ptr        <= {DEPTH_LOG2{1'b0}};
            r_rd_ptr        <= {DEPTH_LOG2{1'b0}};
            r_level         <= {CW{1'b0}};
            r_staged        <= {CW{1'b0}};
            r_frames        <= {CW{1'b0}};
            r_staged_frames <= {CW{1'b0}};
        end else begin
            if (fetch) begin
                r_head_valid <= 1'b1;
                r_rd_ptr     <= r_rd_ptr + 1'b1;
            end else if (take) begin
                r_head_valid <= 1'b0;
            end
            if (commit) begin
                r_wr_ptr        <= r_wr_ptr + staged_now[DEPTH_LOG2-1:0];
                r_level         <= r_level + staged_now - {{DEPTH_LOG2{1'b0}}, take};
                r_frames        <= r_frames + staged_frames_now - {{DEPTH_LOG2{1'b0}}, take && !head_port && head_last};
                r_staged        <= {CW{1'b0}};
                r_staged_frames <= {CW{1'b0}};
            end else begin
                r_level         <= r_level - {{DEPTH_LOG2{1'b0}}, take};
                r_frames        <= r_frames - {{DEPTH_LOG2{1'b0}}, take && !head_port && head_last};
                r_staged        <= i_discard ? {CW{1'b0}} : staged_now;
                r_staged_frames <= i_discard ? {CW{1'b0}} : staged_frames_now;
            end
        end
        if (flush || i_discard) o_wr_overflow <= 1'b0;
        else if (i_wr_valid && !o_wr_room) o_wr_overflow <= 1'b1;
    end

    assign o_level    = r_level;
    assign o_staged   = r_staged;
    assign o_frames   = r_frames;
    assign o_ld_valid = r_head_valid && !head_port;
    assign o_gv_valid = r_head_valid && head_port;
    assign o_ld_data  = r_head[WB-1:0];
    assign o_gv_data  = r_head[WB-1:0];
    assign o_ld_last  = head_last;
    assign o_gv_last  = head_last;

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job segment_queue). The counts are consistent and never
    // wrap; one chosen entry (any address, any content, written at any time) is followed from
    // its write to its taking: it is invisible while staged, dropped by a discard or flush, and
    // once committed it reaches the head exactly when every entry written before it and still
    // in the queue has been taken, with its content unchanged. Since the entry is arbitrary, no
    // word is lost, duplicated, changed or reordered.
    localparam [CW-1:0] ONE = {{DEPTH_LOG2{1'b0}}, 1'b1};
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);

    // The counts.
    always @(*) if (f_past_valid) begin
        assert({1'b0, r_level} + {1'b0, r_staged} <= {1'b0, DEPTH});  // no wrap: level + staged + free = DEPTH
        assert(o_free == DEPTH - r_level - r_staged);
        assert(!r_head_valid || r_level != {CW{1'b0}});
        // the committed entries in the RAM lie between the pointers
        assert(r_wr_ptr - r_rd_ptr == unread[DEPTH_LOG2-1:0]);
        assert(o_ld_valid + o_gv_valid == {1'b0, r_head_valid});
    end

    // The chosen entry.
    (* anyconst *) reg [DEPTH_LOG2-1:0] f_addr;
    (* anyconst *) reg [EW-1:0]         f_entry;
    reg          f_active = 1'b0;     // written and neither taken nor dropped
    reg          f_committed = 1'b0;  // ... and committed
    reg [CW-1:0] f_ahead;             // entries ahead of it in the queue (committed or staged)
    wire [DEPTH_LOG2-1:0] f_write_addr = r_wr_ptr + r_staged[DEPTH_LOG2-1:0];
    wire f_written = write && f_write_addr == f_addr && {i_wr_last, i_wr_port, i_wr_word} == f_entry;
    wire f_taken   = f_active && f_committed && f_ahead == {CW{1'b0}} && take;
    always @(posedge i_clk) begin
        if (i_reset) begin
            f_active <= 1'b0;
            f_committed <= 1'b0;
        end else if (f_written && !f_active) begin
            // the entry, and every entry ahead of it, stays or goes with this clock's commit/discard
            f_active    <= !i_discard;
            f_committed <= commit;
            f_ahead     <= r_level + r_staged - {{DEPTH_LOG2{1'b0}}, take};
        end else if (f_active) begin
            if (flush || (!f_committed && i_discard) || f_taken) f_active <= 1'b0;
            if (commit) f_committed <= 1'b1;
            f_ahead <= f_ahead - {{DEPTH_LOG2{1'b0}}, take};
        end
    end
    wire [CW-1:0] f_in_ram = f_ahead - {{DEPTH_LOG2{1'b0}}, r_head_valid};  // its place among the unread
    always @(*) if (f_past_valid && f_active) begin
        if (!f_committed) begin
            // staged: behind every committed entry, in the staged region, not visible
            assert(f_ahead >= r_level && f_ahead - r_level < r_staged);
            assert(f_addr == r_wr_ptr + (f_ahead[DEPTH_LOG2-1:0] - r_level[DEPTH_LOG2-1:0]));
            assert(r_mem[f_addr] == f_entry);
        end else begin
            assert(f_ahead < r_level);
            if (f_ahead == {CW{1'b0}} && r_head_valid) begin
                assert(r_head == f_entry);                             // at the head, unchanged
            end else begin
                assert(f_in_ram < unread);
                assert(f_addr == r_rd_ptr + f_in_ram[DEPTH_LOG2-1:0]);
                assert(r_mem[f_addr] == f_entry);
            end
        end
    end

    // The head is stable while it waits; zero idle clocks; a flush empties.
    always @(posedge i_clk) if (f_past_valid && !$past(i_reset)) begin
        if ($past(r_head_valid && !take && !flush)) assert(r_head_valid && r_head == $past(r_head));
        // taken with more committed entries behind it: the next is at the head in the next clock
        if ($past(take && r_level > ONE)) assert(r_head_valid);
        // a commit into an empty queue of entries staged earlier shows its first one at once
        if ($past(commit && !r_head_valid && r_staged != {CW{1'b0}})) assert(r_head_valid);
        if ($past(i_flush)) assert(r_level == {CW{1'b0}} && r_staged == {CW{1'b0}} && !r_head_valid && !o_wr_overflow);
        if ($past(i_wr_valid && !o_wr_room && !flush && !i_discard)) assert(o_wr_overflow);
    end
    always @(*) if (f_past_valid && !i_reset) begin
        cover(r_level == DEPTH);                                        // full
        cover(r_level == DEPTH && r_wr_ptr != {DEPTH_LOG2{1'b0}});      // full, the entries wrapping round the array end
        cover(f_taken && f_addr == {DEPTH_LOG2{1'b0}} && r_rd_ptr == {{(DEPTH_LOG2-1){1'b0}}, 1'b1} && r_level > ONE);  // back to back
        cover(f_active && f_committed && r_staged != {CW{1'b0}} && r_head_valid && head_port);
        cover(o_wr_overflow);
    end
`endif
endmodule
