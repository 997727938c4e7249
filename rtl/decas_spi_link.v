// decas_spi_link -- the motion card's host link layer on SPI (docs/card.md, "Host link").
//
// One frame is one SPI transaction (CS low ... CS high), mode 0 (both sides sample on the
// rising SCLK edge and change after the falling one; the link changes MISO right after the
// rising edge it saw, which the host samples one SCLK period later), MSB first:
//   MOSI  CMD SEQ LEN_HI LEN_LO payload[LEN] CRC_HI CRC_LO | turnaround | (don't care)
//   MISO  0x00 ...                                          | 0x00       | RSTATUS SEQ RLEN_HI
//         RLEN_LO payload[RLEN] RCRC_HI RCRC_LO, then 0x00
// The CRCs are CRC-16/CCITT-FALSE (decas_crc16) over the bytes before them. The link only
// frames: it hands the header and each payload byte to the command unit as they arrive (to be
// staged), then tells it whether the CRC matched (o_rx_good / o_rx_crc_error) or the frame
// broke off (o_rx_abort: drop what was staged). After o_rx_good the command unit presents its
// reply (i_tx_status, i_tx_len) before the turnaround byte ends and answers payload reads
// (o_tx_index, i_tx_byte one clock later). On a CRC mismatch the link replies by itself
// (DECAS_CARD_STATUS_CRC_ERROR, no payload).
//
// Link-level rejections, counted: a LEN above MAX_PAYLOAD (no o_rx_header; the rest of the
// transaction is ignored, MISO stays 0: o_frame_errors), CS rising before the request's last
// CRC bit (o_rx_abort, o_frame_errors), a CRC mismatch (o_rx_crc_error, o_crc_errors).
//
// Timing: the card clock must be at least 4 times SCLK, each SCLK phase at least 2 card clocks
// long, CS low at least 2 card clocks before the first rising SCLK edge and high at least
// 2 card clocks between transactions. The pins pass 2-FF synchronizers; a rising SCLK edge
// is acted on at the third card clock edge after it (MOSI sampled there as synchronized with
// it), and MISO changes at that edge, i.e. at most 3 card clocks after SCLK rose.
//
// Parameters:
//   MAX_PAYLOAD  1 .. 65535: the largest request payload (LEN) the link accepts
`default_nettype none
`include "decas_defs.vh"

module decas_spi_link #(
    parameter integer MAX_PAYLOAD = 255  // largest request payload in bytes (1..65535)
) (
    input  wire        i_clk,
    input  wire        i_reset,          // synchronous: no transaction, counters 0, MISO 0
    // SPI pins (asynchronous to i_clk)
    input  wire        i_sclk,
    input  wire        i_cs_n,
    input  wire        i_mosi,
    output reg         o_miso,           // registered
    // Request, to the command unit
    output reg         o_rx_header,      // pulse: bytes 0..3 are in, LEN <= MAX_PAYLOAD
    output reg  [7:0]  o_rx_cmd,         // with o_rx_header; held until the next frame's header
    output reg  [7:0]  o_rx_seq,
    output reg  [15:0] o_rx_len,
    output reg         o_rx_byte_valid,  // pulse: payload byte o_rx_index arrived
    output reg  [7:0]  o_rx_byte,
    output reg  [15:0] o_rx_index,
    output reg         o_rx_good,        // pulse: the request is complete and its CRC matched
    output reg         o_rx_crc_error,   // pulse: complete, CRC mismatch (the link replies CRC_ERROR)
    output reg         o_rx_abort,       // pulse: CS rose before the request was complete
    // Reply, from the command unit (after o_rx_good)
    input  wire [7:0]  i_tx_status,      // sampled when the turnaround byte ends
    input  wire [15:0] i_tx_len,         // likewise: RLEN
    output reg  [15:0] o_tx_index,       // the reply payload byte the link reads next ...
    input  wire [7:0]  i_tx_byte,        // ... shown here from the clock after o_tx_index changed
    // Counters and state
    output reg  [15:0] o_crc_errors,     // saturating
    output reg  [15:0] o_frame_errors,   // saturating: oversize LEN, truncated requests
    output reg  [15:0] o_frames_good,    // wrapping
    output wire        o_busy            // in a transaction (CS low, as synchronized)
);
    generate
        if (MAX_PAYLOAD < 1 || MAX_PAYLOAD > 65535) begin : g_bad_max_payload
            $error("decas_spi_link: MAX_PAYLOAD must be 1 .. 65535");
            decas_illegal_parameter_spi_link_max_payload u_illegal ();
        end
    endgenerate

    localparam [15:0] CRC_INIT   = `DECAS_CARD_CRC_INIT;
    localparam [7:0]  CRC_ERROR  = `DECAS_CARD_STATUS_CRC_ERROR;
    localparam [16:0] MAX_LEN    = MAX_PAYLOAD[16:0];
    localparam [15:0] COUNT_MAX  = 16'hFFFF;

    // Where the transaction is: the request's header, payload and CRC, the turnaround byte, the
    // reply's header, payload and CRC, then nothing more (after the reply or an oversize LEN).
    // In the turnaround and reply phases the phase names the byte loaded at the next byte end.
    localparam [2:0] PH_HDR  = 3'd0;
    localparam [2:0] PH_PAY  = 3'd1;
    localparam [2:0] PH_CRC  = 3'd2;
    localparam [2:0] PH_TURN = 3'd3;
    localparam [2:0] PH_RHDR = 3'd4;
    localparam [2:0] PH_RPAY = 3'd5;
    localparam [2:0] PH_RCRC = 3'd6;
    localparam [2:0] PH_DONE = 3'd7;

    // 2-FF synchronizers; r_sclk_last finds the rising edge. Reset to the idle bus.
    reg r_sclk_meta, r_sclk_sync, r_sclk_last;
    reg r_cs_meta, r_cs_sync;
    reg r_mosi_meta, r_mosi_sync;

    reg        r_active;    // a transaction is open
    reg [2:0]  r_phase;
    reg [2:0]  r_bit;       // bits of the present byte already clocked (mod 8)
    reg [6:0]  r_rx_shift;  // the last 7 MOSI bits (those of the present byte so far)
    reg [15:0] r_cnt;       // byte within the phase (header 0..3, payload, CRC 0..1, reply header 1..3)
    reg [23:0] r_hdr;       // CMD, SEQ, LEN_HI as they arrive
    reg [15:0] r_rx_crc;    // CRC of the request bytes so far (frozen over its CRC field)
    reg [7:0]  r_crc_hi;    // the received CRC_HI
    reg        r_crc_bad;   // the request failed its CRC: the link replies CRC_ERROR itself
    reg [7:0]  r_tx_shift;  // MISO bits still to go of the present byte, MSB first
    reg [15:0] r_tx_len;    // RLEN of the reply
    reg [15:0] r_tx_crc;    // CRC of the reply bytes loaded so far

    wire cs_low    = !r_cs_sync;
    wire start     = cs_low && !r_active;
    wire stop      = !cs_low && r_active;
    wire rise      = cs_low && r_active && r_sclk_sync && !r_sclk_last;
    wire byte_done = rise && r_bit == 3'd7;
    wire [7:0] rx_byte = {r_rx_shift[6:0], r_mosi_sync};  // the byte with this bit
    wire request_open  = r_phase == PH_HDR || r_phase == PH_PAY || r_phase == PH_CRC;

    wire [15:0] rx_crc_next;
    decas_crc16 u_rx_crc (.i_crc(r_rx_crc), .i_byte(rx_byte), .o_crc(rx_crc_next));

    wire [15:0] header_len = {r_hdr[7:0], rx_byte};  // LEN when the 4th byte ends
    wire        oversize   = {1'b0, header_len} > MAX_LEN;
    wire        crc_match  = {r_crc_hi, rx_byte} == r_rx_crc;

    // The reply: the byte loaded into the MISO shift register at the end of a byte.
    wire [7:0]  tx_status = r_crc_bad ? CRC_ERROR : i_tx_status;
    wire [15:0] tx_len    = r_crc_bad ? 16'd0 : i_tx_len;
    reg  [7:0]  tx_load;
    always @(*) begin
        case (r_phase)
            PH_TURN: tx_load = tx_status;
            PH_RHDR: tx_load = r_cnt[1:0] == 2'd1 ? o_rx_seq : (r_cnt[1:0] == 2'd2 ? r_tx_len[15:8] : r_tx_len[7:0]);
            PH_RPAY: tx_load = i_tx_byte;
            PH_RCRC: tx_load = r_cnt[0] ? r_tx_crc[7:0] : r_tx_crc[15:8];
            default: tx_load = 8'h00;
        endcase
    end
    wire [15:0] tx_crc_next;
    decas_crc16 u_tx_crc (.i_crc(r_phase == PH_TURN ? CRC_INIT : r_tx_crc), .i_byte(tx_load), .o_crc(tx_crc_next));
    wire        tx_last_byte = {1'b0, o_tx_index} + 17'd1 == {1'b0, r_tx_len};
    wire        rx_last_byte = {1'b0, r_cnt} + 17'd1 == {1'b0, o_rx_len};

    wire frame_error = (stop && request_open) || (byte_done && r_phase == PH_HDR && r_cnt[1:0] == 2'd3 && oversize);

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_sclk_meta <= 1'b0; r_sclk_sync <= 1'b0; r_sclk_last <= 1'b0;
            r_cs_meta   <= 1'b1; r_cs_sync   <= 1'b1;
            r_mosi_meta <= 1'b0; r_mosi_sync <= 1'b0;
        end else begin
            r_sclk_meta <= i_sclk; r_sclk_sync <= r_sclk_meta; r_sclk_last <= r_sclk_sync;
            r_cs_meta   <= i_cs_n; r_cs_sync   <= r_cs_meta;
            r_mosi_meta <= i_mosi; r_mosi_sync <= r_mosi_meta;
        end
    end

    always @(posedge i_clk) begin
        if (i_reset) begin
            r_active        <= 1'b0;
            r_phase         <= PH_DONE;
            r_bit           <= 3'd0;
            r_rx_shift      <= 7'h00;
            r_cnt           <= 16'd0;
            r_hdr           <= 24'd0;
            r_rx_crc        <= CRC_INIT;
            r_crc_hi        <= 8'h00;
            r_crc_bad       <= 1'b0;
            r_tx_shift      <= 8'h00;
            r_tx_len        <= 16'd0;
            r_tx_crc        <= CRC_INIT;
            o_miso          <= 1'b0;
            o_rx_header     <= 1'b0;
            o_rx_cmd        <= 8'h00;
            o_rx_seq        <= 8'h00;
            o_rx_len        <= 16'd0;
            o_rx_byte_valid <= 1'b0;
            o_rx_byte       <= 8'h00;
            o_rx_index      <= 16'd0;
            o_rx_good       <= 1'b0;
            o_rx_crc_error  <= 1'b0;
            o_rx_abort      <= 1'b0;
            o_tx_index      <= 16'd0;
            o_crc_errors    <= 16'd0;
            o_frame_errors  <= 16'd0;
            o_frames_good   <= 16'd0;
        end else begin
            o_rx_header     <= 1'b0;
            o_rx_byte_valid <= 1'b0;
            o_rx_good       <= 1'b0;
            o_rx_crc_error  <= 1'b0;
            o_rx_abort      <= 1'b0;
            if (frame_error && o_frame_errors != COUNT_MAX) o_frame_errors <= o_frame_errors + 16'd1;
            if (start) begin
                r_active   <= 1'b1;
                r_phase    <= PH_HDR;
                r_bit      <= 3'd0;
                r_cnt      <= 16'd0;
                r_rx_crc   <= CRC_INIT;
                r_crc_bad  <= 1'b0;
                r_tx_shift <= 8'h00;
                o_miso     <= 1'b0;
                o_tx_index <= 16'd0;
            end
            if (stop) begin
                r_active <= 1'b0;
                o_miso   <= 1'b0;
                if (request_open) o_rx_abort <= 1'b1;
            end
            if (rise) begin
                r_bit      <= r_bit + 3'd1;
                r_rx_shift <= rx_byte[6:0];
                // MISO: the next bit, right after the rising edge; a new byte at a byte end
                if (byte_done) begin
                    o_miso     <= tx_load[7];
                    r_tx_shift <= {tx_load[6:0], 1'b0};
                end else begin
                    o_miso     <= r_tx_shift[7];
                    r_tx_shift <= {r_tx_shift[6:0], 1'b0};
                end
            end
            if (byte_done) begin
                case (r_phase)
                    PH_HDR: begin
                        r_rx_crc <= rx_crc_next;
                        r_hdr    <= {r_hdr[15:0], rx_byte};
                        r_cnt    <= r_cnt + 16'd1;
                        if (r_cnt[1:0] == 2'd3) begin
                            r_cnt <= 16'd0;
                            if (oversize) begin
                                r_phase <= PH_DONE;
                            end else begin
                                o_rx_header <= 1'b1;
                                o_rx_cmd    <= r_hdr[23:16];
                                o_rx_seq    <= r_hdr[15:8];
                                o_rx_len    <= header_len;
                                r_phase     <= header_len == 16'd0 ? PH_CRC : PH_PAY;
                            end
                        end
                    end
                    PH_PAY: begin
                        r_rx_crc        <= rx_crc_next;
                        o_rx_byte_valid <= 1'b1;
                        o_rx_byte       <= rx_byte;
                        o_rx_index      <= r_cnt;
                        if (rx_last_byte) begin
                            r_cnt   <= 16'd0;
                            r_phase <= PH_CRC;
                        end else begin
                            r_cnt <= r_cnt + 16'd1;
                        end
                    end
                    PH_CRC: begin
                        if (r_cnt[0] == 1'b0) begin
                            r_crc_hi <= rx_byte;
                            r_cnt    <= 16'd1;
                        end else begin
                            r_cnt   <= 16'd0;
                            r_phase <= PH_TURN;
                            if (crc_match) begin
                                o_rx_good     <= 1'b1;
                                o_frames_good <= o_frames_good + 16'd1;
                            end else begin
                                o_rx_crc_error <= 1'b1;
                                r_crc_bad      <= 1'b1;
                                if (o_crc_errors != COUNT_MAX) o_crc_errors <= o_crc_errors + 16'd1;
                            end
                        end
                    end
                    PH_TURN: begin  // RSTATUS goes out; RLEN is taken now
                        r_tx_len <= tx_len;
                        r_tx_crc <= tx_crc_next;
                        r_cnt    <= 16'd1;
                        r_phase  <= PH_RHDR;
                    end
                    PH_RHDR: begin  // SEQ, RLEN_HI, RLEN_LO
                        r_tx_crc <= tx_crc_next;
                        if (r_cnt[1:0] == 2'd3) begin
                            r_cnt   <= 16'd0;
                            r_phase <= r_tx_len == 16'd0 ? PH_RCRC : PH_RPAY;
                        end else begin
                            r_cnt <= r_cnt + 16'd1;
                        end
                    end
                    PH_RPAY: begin
                        r_tx_crc   <= tx_crc_next;
                        o_tx_index <= o_tx_index + 16'd1;
                        if (tx_last_byte) begin
                            r_cnt   <= 16'd0;
                            r_phase <= PH_RCRC;
                        end
                    end
                    PH_RCRC: begin
                        if (r_cnt[0] == 1'b0) r_cnt <= 16'd1;
                        else                  r_phase <= PH_DONE;
                    end
                    default: ;  // PH_DONE: MISO stays 0
                endcase
            end
        end
    end

    assign o_busy = r_active;

`ifdef FORMAL
    // ------------------------------------------------------------------------------------------
    // Formal properties (docs/formal.md, job spi_link). The pins are arbitrary. A shadow
    // receiver of its own (byte count, LEN, a bit-serial CRC over bytes 0 .. 3+LEN, the CRC
    // field as received) decides where the request ends and whether its CRC matched; the link
    // must report exactly that, and each payload byte with the shadow's index and value.
    reg f_past_valid = 1'b0;
    always @(posedge i_clk) f_past_valid <= 1'b1;
    always @(*) if (!f_past_valid) assume(i_reset);

    function [15:0] f_crc_byte(input [15:0] crc, input [7:0] b);  // eight steps of the division
        integer n;
        begin
            f_crc_byte = crc;
            for (n = 7; n >= 0; n = n - 1)
                f_crc_byte = (f_crc_byte[15] ^ b[n]) ? {f_crc_byte[14:0], 1'b0} ^ 16'h1021 : {f_crc_byte[14:0], 1'b0};
        end
    endfunction

    reg [2:0]  f_bit;         // bits of the present byte
    reg [7:0]  f_shift;       // the last 8 bits
    reg [17:0] f_bytes;       // whole request bytes received
    reg [15:0] f_len;         // LEN as the shadow assembled it
    reg [15:0] f_crc;         // CRC over the whole bytes 0 .. 3+LEN received
    reg [15:0] f_field;       // the received CRC field
    reg        f_complete;    // the shadow saw the request's last bit
    reg        f_oversize;    // the shadow saw a LEN above MAX_PAYLOAD
    reg        f_header;      // o_rx_header came in this transaction
    reg        f_outcome;     // good, crc_error or abort came in this transaction
    reg        f_reply_over;  // a byte ended after the reply's last byte was loaded
    wire [7:0]  f_byte      = {f_shift[6:0], r_mosi_sync};
    wire [17:0] f_req_bytes = 18'd6 + {2'b00, f_len};  // the request's length once LEN is in
    wire        f_in_crc    = f_bytes >= 18'd4 && f_bytes + 18'd2 >= f_req_bytes;
    always @(posedge i_clk) begin
        if (i_reset || start) begin
            f_bit <= 3'd0; f_bytes <= 18'd0; f_crc <= CRC_INIT; f_complete <= 1'b0; f_oversize <= 1'b0;
            f_header <= 1'b0; f_outcome <= 1'b0; f_reply_over <= 1'b0;
        end else begin
            if (rise && !f_complete && !f_oversize) begin
                f_bit   <= f_bit + 3'd1;
                f_shift <= f_byte;
                if (f_in_crc) f_field <= {f_field[14:0], r_mosi_sync};
                if (f_bit == 3'd7) begin
                    f_bytes <= f_bytes + 18'd1;
                    if (!f_in_crc) f_crc <= f_crc_byte(f_crc, f_byte);
                    if (f_bytes == 18'd2) f_len[15:8] <= f_byte;
                    if (f_bytes == 18'd3) begin
                        f_len[7:0] <= f_byte;
                        if ({1'b0, f_len[15:8], f_byte} > MAX_LEN) f_oversize <= 1'b1;
                    end
                    if (f_bytes >= 18'd4 && f_bytes + 18'd1 == f_req_bytes) f_complete <= 1'b1;
                end
            end
            if (o_rx_header) f_header <= 1'b1;
            if (o_rx_good || o_rx_crc_error || o_rx_abort) f_outcome <= 1'b1;
            if (byte_done && r_phase == PH_DONE && f_complete) f_reply_over <= 1'b1;
        end
    end

    // The link and the shadow agree on where the request is (the induction needs these).
    wire [7:0] f_low_bits = ~(8'hFF << r_bit);  // the bits of the present byte so far
    always @(*) if (f_past_valid && !i_reset && r_active) begin
        if (request_open) assert(!f_complete && !f_oversize && r_bit == f_bit && ((r_rx_shift ^ f_shift[6:0]) & f_low_bits[6:0]) == 7'h00
                                 && r_rx_crc == f_crc && f_in_crc == (r_phase == PH_CRC) && !r_crc_bad);
        if (r_phase == PH_HDR) assert(f_bytes == {2'b00, r_cnt} && r_cnt <= 16'd3 && !f_header && !f_outcome);
        if (r_phase == PH_HDR && r_cnt == 16'd3) assert(r_hdr[7:0] == f_len[15:8]);
        if (r_phase == PH_PAY) assert(f_bytes == 18'd4 + {2'b00, r_cnt} && r_cnt < o_rx_len);
        if (r_phase == PH_CRC) assert(f_bytes == 18'd4 + {2'b00, o_rx_len} + {2'b00, r_cnt} && r_cnt <= 16'd1
                                      && ((f_field[7:0] ^ f_shift) & (r_cnt == 16'd1 ? 8'hFF : f_low_bits)) == 8'h00);
        if (r_phase == PH_CRC && r_cnt == 16'd1) assert(r_crc_hi == f_field[7 + r_bit -: 8]);
        if (r_phase == PH_PAY || r_phase == PH_CRC) assert(o_rx_len == f_len && o_rx_len <= MAX_LEN[15:0]
                                                          && (f_header || o_rx_header) && !f_outcome);
        if (!request_open) assert(f_complete || f_oversize);
        if (r_phase == PH_DONE && !f_complete) assert(f_oversize);
        if (f_oversize) assert(r_phase == PH_DONE && !f_header && !o_rx_header);
        if (r_phase == PH_TURN) assert(r_crc_bad == (f_field != f_crc));
        if (f_reply_over) assert(r_phase == PH_DONE && f_complete);
        // MISO is 0 until the reply and after it
        if (request_open || r_phase == PH_TURN || f_reply_over || f_oversize) assert(!o_miso && r_tx_shift == 8'h00);
    end
    always @(*) if (f_past_valid && !i_reset) begin
        if (!r_active) assert(!o_miso);
        // outcomes: good / crc_error exactly when the request ends, as its CRC says, once
        if (o_rx_good)      assert(f_complete && f_field == f_crc && f_header && !f_outcome);
        if (o_rx_crc_error) assert(f_complete && f_field != f_crc && f_header && !f_outcome);
        if (o_rx_abort)     assert(!f_outcome && !f_complete);
        assert({1'b0, o_rx_good} + {1'b0, o_rx_crc_error} + {1'b0, o_rx_abort} + {1'b0, o_rx_header} <= 2'd1);
        // each payload byte after the header, with the shadow's index (one up each time) and value
        if (o_rx_byte_valid) assert(f_header && !f_outcome && f_bytes >= 18'd5 && o_rx_index == f_bytes[15:0] - 16'd5
                                    && o_rx_index < o_rx_len && o_rx_byte == f_shift);
        if (o_rx_header) assert(o_rx_len <= MAX_LEN[15:0] && !f_header && o_rx_len == f_len && f_bytes == 18'd4);
    end
    // counters: the saturating ones never wrap, each moves with its event only
    reg [15:0] f_crc_errors_before, f_frame_errors_before, f_good_before;
    reg        f_live = 1'b0;
    always @(posedge i_clk) begin
        f_crc_errors_before   <= o_crc_errors;
        f_frame_errors_before <= o_frame_errors;
        f_good_before         <= o_frames_good;
        f_live                <= f_past_valid && !i_reset;
    end
    always @(*) if (f_live && !i_reset) begin
        assert(o_crc_errors == f_crc_errors_before + {15'd0, o_rx_crc_error && f_crc_errors_before != COUNT_MAX});
        assert(o_frame_errors == f_frame_errors_before || (o_frame_errors == f_frame_errors_before + 16'd1
                                                            && f_frame_errors_before != COUNT_MAX));
        if (o_rx_abort && f_frame_errors_before != COUNT_MAX) assert(o_frame_errors == f_frame_errors_before + 16'd1);
        assert(o_frames_good == f_good_before + {15'd0, o_rx_good});
    end
    // ... and an outcome comes exactly when the frame ends: good or crc_error in the clock after
    // the shadow saw the request's last bit, abort in the clock after CS rose on an unfinished
    // request (so every frame past its header gets exactly one)
    reg f_complete_before = 1'b0;
    reg f_cut_before      = 1'b0;
    always @(posedge i_clk) begin
        f_complete_before <= f_complete && !i_reset && !start;
        f_cut_before      <= stop && !f_complete && !f_oversize && !i_reset;
    end
    always @(*) if (f_live && !i_reset) begin
        assert((o_rx_good || o_rx_crc_error) == (f_complete && !f_complete_before));
        assert(o_rx_abort == f_cut_before);
    end
    always @(*) if (f_past_valid && !i_reset) begin
        cover(o_rx_abort && r_bit == 3'd3);        // a transaction cut inside a byte
        cover(byte_done && r_phase == PH_HDR);    // a first whole byte
    end
`endif
endmodule
