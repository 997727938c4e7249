// decas_defs.vh -- the one list of numeric constants shared by the RTL and the C++ model.
//
// The RTL includes this file; CMake reads the same lines (`define NAME VALUE) and generates
// the C++ header decas/defs_generated.hpp from them, so a constant is written exactly once.
// Keep every line of the form  `define DECAS_NAME <decimal integer>  // comment
// Derived widths (functions of the core parameters) are documented in docs/algorithm.md,
// section 4.5; they are computed as localparams of decas_core (RTL, /*verilator public*/) and
// by decas::CoreConfig (model), and the lockstep tests check that both agree.
`ifndef DECAS_DEFS_VH
`define DECAS_DEFS_VH

// Coordinates of control points are integers in units of 2^-F BLU (F: the path's fraction
// bits) with |c| <= 2^(DECAS_COORD_LIMIT_LOG2 + F), i.e. at most 2^23 BLU.
`define DECAS_COORD_LIMIT_LOG2 23
// Fraction bits F of control points: 0 .. DECAS_MAX_FRACTION_BITS (docs/algorithm.md 4.7).
`define DECAS_MAX_FRACTION_BITS 16
// Weights of rational segments: integers 1 .. 2^DECAS_MAX_WEIGHT_BITS - 1 (docs/algorithm.md 7).
`define DECAS_MAX_WEIGHT_BITS 32
// The rational core's default WEIGHT_BITS (weights below 2^31).
`define DECAS_DEFAULT_WEIGHT_BITS 31
// The importers scale the largest weight of a segment to 2^DECAS_IMPORT_WEIGHT_ONE_LOG2.
`define DECAS_IMPORT_WEIGHT_ONE_LOG2 30
// The importers' default F.
`define DECAS_IMPORT_FRACTION_BITS 8
// Axes of a path and of a core.
`define DECAS_MAX_AXES 6
// Highest Bezier degree the model takes; the core's DEGREE parameter has the same ceiling.
`define DECAS_MAX_DEGREE 15
// A segment runs 2^m iterations, m in [DECAS_MIN_M, ...].
`define DECAS_MIN_M 1
// Largest m the model accepts (also through --m).
`define DECAS_MODEL_MAX_M 32
// Largest value of the core's M_MAX parameter (header field holds 6 bits).
`define DECAS_CORE_MAX_M 30
// Width of one word of the segment load stream.
`define DECAS_LOAD_WORD_BITS 32
// Header word (first word of every segment image): m, degree, tag.
`define DECAS_HDR_M_LSB 0
`define DECAS_HDR_M_BITS 6
`define DECAS_HDR_DEGREE_LSB 8
`define DECAS_HDR_DEGREE_BITS 4
`define DECAS_HDR_TAG_LSB 16
`define DECAS_HDR_TAG_BITS 16
// Values of the core's MODE parameter.
`define DECAS_MODE_EXACT 0
`define DECAS_MODE_PAPER 1
// rational segments, docs/algorithm.md section 7 (polynomial segments run with equal weights)
`define DECAS_MODE_RATIONAL 2

// Values of the core's o_fault_code (sticky, first fault wins; 0 while o_fault is low).
`define DECAS_FAULT_CODE_BITS 3
`define DECAS_FAULT_NONE 0
// paper mode: an integrand update made |Y| > 2^m
`define DECAS_FAULT_PAPER_OVERFLOW 1
// an image header with m outside DECAS_MIN_M .. M_MAX
`define DECAS_FAULT_BAD_M 2
// an image header with a degree outside 1 .. DEGREE
`define DECAS_FAULT_BAD_DEGREE 3
// exact mode: an axis's D_1 register outside [-2^s, 2^s] (the velocity rule broken: the
// iteration would move the axis by more than one step); the iteration is not performed
`define DECAS_FAULT_VELOCITY 4
// rational mode: an axis's remainder T'_0 outside [-V'_0, 2 V'_0) or V'_0 <= 0 (the iteration
// would need two steps, or the image is corrupt); the iteration is not performed (docs/algorithm.md 7.4)
`define DECAS_FAULT_RATIONAL 5

// Width of the core's saturating count of rejected load frames (o_ld_errors).
`define DECAS_LD_ERROR_COUNT_BITS 8
`define DECAS_DATAPATH_PARALLEL 0  // decas_core_synth_top DATAPATH: decas_core, one iteration per clock
`define DECAS_DATAPATH_SERIAL 1  // decas_core_synth_top DATAPATH: decas_serial_core, registers in block RAM

// Feed governor (docs/governor.md)
`define DECAS_GOV_NORM_FRAC_BITS 20  // CF: the norm works in units of 2^-20 BLU
`define DECAS_GOV_CORDIC_STAGES 8  // n: rotations per vectoring CORDIC
`define DECAS_GOV_BUDGET_SHIFT 28  // SH: the budget and the feed have SH more fraction bits than the norm
`define DECAS_GOV_GAIN_Q16_1 107921  // round(K^1 2^16), K = CORDIC gain of 8 stages
`define DECAS_GOV_GAIN_Q16_2 177718  // round(K^2 2^16)
`define DECAS_GOV_GAIN_Q16_3 292656  // round(K^3 2^16)
`define DECAS_GOV_GAIN_Q16_4 481930  // round(K^4 2^16)
`define DECAS_GOV_PROFILE_WORDS 9  // load words of one segment's governor profile (Vc, Vx, a, kd, L)
`define DECAS_GOV_PROFILE_LEN_WORD 7  // L, the segment's length: profile words 7 (low) and 8 (high)
`define DECAS_GOV_STOP_SHIFT 14  // the stop's distance D counts in units of 2^-14 norm units (2^(SH-14) budget units)
`define DECAS_GOV_STOP_AHEAD_LOG2 16  // the stop's remaining length has 16 bits more than a segment's length L (up to 2^16 - 2 queued segments)
`define DECAS_GOV_STOP_FLOOR_LOG2 19  // the stop ahead of an underrun ramps down only while its stopping distance is above 2^19 norm units (half a BLU over G)
`define DECAS_GOV_FAULT_NONE 0  // governor o_fault_code: no fault
`define DECAS_GOV_FAULT_NO_PROFILE 1  // governor o_fault_code: a segment was activated with no profile pending

// The motion card's host link (docs/card.md, "Host link"): reply status codes (RSTATUS) ...
`define DECAS_CARD_STATUS_OK 0  // the command was done
`define DECAS_CARD_STATUS_CRC_ERROR 1  // the request's CRC did not match (the link replies by itself)
`define DECAS_CARD_STATUS_BAD_COMMAND 2  // unknown command, or a payload length wrong for it
`define DECAS_CARD_STATUS_QUEUE_FULL 3  // the segment queue has no room for the pushed data
`define DECAS_CARD_STATUS_NOT_NOW 4  // the command is not allowed in the card's present state
// ... and the command codes (CMD; their meaning is the command unit's, docs/card.md)
`define DECAS_CARD_CMD_NOP 0
`define DECAS_CARD_CMD_READ_STATUS 1
`define DECAS_CARD_CMD_WRITE_CONFIG 2
`define DECAS_CARD_CMD_PUSH 3
`define DECAS_CARD_CMD_START 4
`define DECAS_CARD_CMD_HOLD 5
`define DECAS_CARD_CMD_RESUME 6
`define DECAS_CARD_CMD_OVERRIDE 7
`define DECAS_CARD_CMD_ABORT 8
`define DECAS_CARD_CMD_REARM 9
`define DECAS_CARD_CMD_READ_INFO 10
// Bit c set: command c must not run twice (PUSH, START, HOLD, RESUME, OVERRIDE, ABORT, REARM);
// a repeat of the last request answered is answered from the card's record (docs/card.md, "Repeats").
`define DECAS_CARD_ONCE_ONLY_MASK 1016
// The frame CRC: CRC-16/CCITT-FALSE, polynomial 0x1021, initial value 0xFFFF (decimal here)
`define DECAS_CARD_CRC_POLY 4129
`define DECAS_CARD_CRC_INIT 65535

// The command unit (docs/card.md, "Command unit"): PUSH entries, the config register map and
// the READ_STATUS reply
`define DECAS_CARD_PUSH_ENTRY_BYTES 5  // a PUSH entry: flags byte, then the 32-bit word big-endian
`define DECAS_CARD_PUSH_FLAG_PORT 1  // flags bit mask: 0 core image port, 1 governor profile port
`define DECAS_CARD_PUSH_FLAG_LAST 2  // flags bit mask: the word ends its frame (other bits must be 0)
`define DECAS_CARD_CONFIG_BYTES 5  // WRITE_CONFIG payload: address byte, 32-bit value big-endian
`define DECAS_CARD_OVERRIDE_BYTES 1  // OVERRIDE payload: the feed override in percent
`define DECAS_CARD_REG_AXIS_SHIFT 3  // axis a's registers are at (a << 3) + field
`define DECAS_CARD_REG_STEP_LEN 0  // field: step_len (TIMING_BITS; only while idle)
`define DECAS_CARD_REG_STEP_SPACE 1  // field: step_space
`define DECAS_CARD_REG_DIR_SETUP 2  // field: dir_setup
`define DECAS_CARD_REG_DIR_HOLD 3  // field: dir_hold
`define DECAS_CARD_REG_POLARITY 4  // field: polarity bits (masks below)
`define DECAS_CARD_POLARITY_STEP_INVERT 1  // polarity bit mask: the step pin is active low
`define DECAS_CARD_POLARITY_DIR_INVERT 2  // polarity bit mask: the dir pin is high for the positive direction
`define DECAS_CARD_REG_OVERRIDE 128  // the feed override register (any time)
`define DECAS_CARD_OVERRIDE_MIN 1  // feed override range, percent
`define DECAS_CARD_OVERRIDE_MAX 200
`define DECAS_CARD_OVERRIDE_RESET 100
`define DECAS_CARD_REG_OVERRIDE_FULL 129  // the override at which the profiles run as planned (only while idle)
`define DECAS_CARD_OVERRIDE_FULL_MIN 100  // its range, percent
`define DECAS_CARD_OVERRIDE_FULL_MAX 200
`define DECAS_CARD_OVERRIDE_FULL_RESET 100
`define DECAS_CARD_REG_OVERRIDE_RAMP 130  // clocks per percent of the effective override's ramp (only while idle)
`define DECAS_CARD_OVERRIDE_RAMP_MIN 1
`define DECAS_CARD_OVERRIDE_RAMP_MAX 65535
`define DECAS_CARD_OVERRIDE_RAMP_RESET 1
`define DECAS_CARD_STATUS_HEAD_BYTES 14  // READ_STATUS reply: state, 6 16-bit fields, ...
`define DECAS_CARD_STATUS_POSITION_BYTES 4  // ... then a 32-bit position per axis
// READ_INFO reply: what the card was built as, so that a host plans for it (docs/card.md)
`define DECAS_CARD_INFO_BYTES 13  // magic (4), version, DEGREE, AXES, M_MAX, FRAC_BITS, QUEUE_DEPTH_LOG2, TIMING_BITS, MAX_PAYLOAD (2)
`define DECAS_CARD_INFO_MAGIC 1145258323  // bytes 0..3 big-endian: "DCAS" (0x44434153)
`define DECAS_CARD_INFO_VERSION 2  // byte 4: the layout of this reply and of the card's frames
// The card state byte (READ_STATUS byte 0, decas_card o_state; docs/card.md, "Card top"): bit masks.
`define DECAS_CARD_STATE_STARTED 1  // START was taken (cleared by an e-stop, abort or fault)
`define DECAS_CARD_STATE_FEED_HOLD 2  // HOLD was taken and no RESUME since: the feed ramps to 0
`define DECAS_CARD_STATE_BUSY 4  // the core has a segment active
`define DECAS_CARD_STATE_HELD 8  // in a feed hold with the governor's feed at 0
`define DECAS_CARD_STATE_UNDERRUN 16  // sticky: the core ran out of segments while started (cleared by START, REARM)
`define DECAS_CARD_STATE_ESTOP_LATCHED 32  // nothing moves until REARM (also after reset)
`define DECAS_CARD_STATE_ESTOP_PIN 64  // the e-stop input, as synchronized, is active now
`define DECAS_CARD_STATE_FAULT 128  // sticky: a core, governor or step-stage fault latched the e-stop (cleared by REARM)

`endif
