// decas_crc16 -- one byte of CRC-16/CCITT-FALSE, combinational (docs/card.md, "Host link"):
// polynomial x^16 + x^12 + x^5 + 1 (DECAS_CARD_CRC_POLY, 0x1021), not reflected, MSB first,
// no final XOR; a frame's CRC starts at DECAS_CARD_CRC_INIT (0xFFFF). The check value of the
// ASCII bytes "123456789" is 0x29B1.
//
// The byte is folded in at once with the closed form of the eight shift-and-XOR steps of
// the polynomial division: x = crc[15:8] ^ byte, x ^= x >> 4, then
// crc' = (crc << 8) ^ (x << 12) ^ (x << 5) ^ x (16 bits). The C++ model computes it bit by
// bit (decas::card::crc16_update), so the lockstep compares two different derivations.
`default_nettype none

module decas_crc16 (
    input  wire [15:0] i_crc,   // CRC of the bytes before this one
    input  wire [7:0]  i_byte,  // the next byte
    output wire [15:0] o_crc    // CRC including i_byte
);
    wire [7:0] folded = i_crc[15:8] ^ i_byte;
    wire [7:0] x      = folded ^ {4'b0000, folded[7:4]};
    assign o_crc = {i_crc[7:0], 8'h00} ^ {x[3:0], 12'h000} ^ {3'b000, x, 5'b00000} ^ {8'h00, x};
endmodule
