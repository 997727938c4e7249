// decas_paper_axis -- one axis of the paper mode (docs/algorithm.md section 3).
//
// N*(N+1)/2 DDA integrators (r, k), r = 1 .. N, k = 0 .. N-r, all iterating in parallel from
// the old register values. Integrator (r, k) with r >= 2 corrects its integrand by the pulses
// of its parents (r-1, k) and (r-1, k+1). The tool is level d point 0, d = degree of the active
// segment (i_deg_onehot, bit d set): a multiplexer over the levels. o_over: some integrator of
// the segment's own cascade (r + k <= d, i_deg_therm) gets |Y| > 2^m from this iteration's
// update (registered: o_over is high the clock after that iteration); integrators outside it (zero in the image) are not checked because they do not
// influence the tool.
//
// Integrator index, the order of the image (section 6):
//   idx(r, k) = (r-1)*(N+1) - (r-1)*r/2 + k.
//
// Parameters:
//   N      the core's DEGREE
//   M_MAX  largest m (accumulator M_MAX bits, integrand M_MAX+2 bits in the image)
//   YRW    integrand register width (>= M_MAX+2; decas_core's PAPER_INTEGRAND_REG_WIDTH)
`default_nettype none

module decas_paper_axis #(
    parameter integer N     = 3,   // DEGREE
    parameter integer M_MAX = 20,  // largest m
    parameter integer YRW   = 22   // integrand register width
) (
    input  wire                           i_clk,
    input  wire                           i_reset,       // synchronous: clears the registers
    input  wire                           i_load,        // activation
    input  wire                           i_iter,        // one iteration (ignored when i_load)
    input  wire [N*(N+1)/2*(M_MAX+2)-1:0] i_y_init,      // Y(0) of integrator idx at [idx*(M_MAX+2) +: M_MAX+2]
    input  wire [M_MAX-1:0]               i_a_init,      // 2^(m-1) of the segment being activated
    input  wire [M_MAX:0]                 i_m_onehot,    // bit m set (active segment)
    input  wire [M_MAX+1:0]               i_mask,        // 2^m - 1 (active segment)
    input  wire [N:1]                     i_deg_onehot,  // bit d set (active segment)
    input  wire [N:1]                     i_deg_therm,   // bit j set iff d >= j
    output wire                           o_step,        // the tool pulses
    output wire                           o_dir,         // 1 = the pulse is -1
    output reg                            o_over         // registered: the last iteration's update overflowed
);
    localparam integer NI = N * (N + 1) / 2;  // integrators
    localparam integer YW = M_MAX + 2;        // integrand width

    wire [NI-1:0] pos;
    wire [NI-1:0] neg;
    wire [NI-1:0] over;
    wire [NI-1:0] checked;   // integrator belongs to the segment's own cascade
    wire [N:1]    tool_pos;  // pulse of point 0 of each level
    wire [N:1]    tool_neg;

    genvar r, k;
    generate
        for (r = 1; r <= N; r = r + 1) begin : g_level
            for (k = 0; k <= N - r; k = k + 1) begin : g_point
                localparam integer IDX = (r - 1) * (N + 1) - (r - 1) * r / 2 + k;
                // Parents (r-1, k) and (r-1, k+1); level 1 has none (tied to 0).
                wire lo_pos, lo_neg, hi_pos, hi_neg;
                if (r >= 2) begin : g_parents
                    localparam integer LO = (r - 2) * (N + 1) - (r - 2) * (r - 1) / 2 + k;
                    assign lo_pos = pos[LO];
                    assign lo_neg = neg[LO];
                    assign hi_pos = pos[LO + 1];
                    assign hi_neg = neg[LO + 1];
                end else begin : g_no_parents
                    assign lo_pos = 1'b0;
                    assign lo_neg = 1'b0;
                    assign hi_pos = 1'b0;
                    assign hi_neg = 1'b0;
                end
                decas_paper_integrator #(.R(r), .M_MAX(M_MAX), .YRW(YRW)) u_int (
                    .i_clk     (i_clk),
                    .i_reset   (i_reset),
                    .i_load    (i_load),
                    .i_iter    (i_iter),
                    .i_a_init  (i_a_init),
                    .i_y_init  (i_y_init[IDX*YW +: YW]),
                    .i_m_onehot(i_m_onehot),
                    .i_mask    (i_mask),
                    .i_lo_pos  (lo_pos),
                    .i_lo_neg  (lo_neg),
                    .i_hi_pos  (hi_pos),
                    .i_hi_neg  (hi_neg),
                    .o_pos     (pos[IDX]),
                    .o_neg     (neg[IDX]),
                    .o_over    (over[IDX])
                );
                assign checked[IDX] = i_deg_therm[r + k];
                if (k == 0) begin : g_tool
                    assign tool_pos[r] = pos[IDX];
                    assign tool_neg[r] = neg[IDX];
                end
            end
        end
    endgenerate

    wire sel_pos;
    wire sel_neg;
    decas_bit_select #(.WIDTH(N)) u_tool_pos (.i_bits(tool_pos), .i_onehot(i_deg_onehot), .o_bit(sel_pos));
    decas_bit_select #(.WIDTH(N)) u_tool_neg (.i_bits(tool_neg), .i_onehot(i_deg_onehot), .o_bit(sel_neg));
    assign o_step = sel_pos | sel_neg;
    assign o_dir  = sel_neg;
    // Registered here (one clock after the iteration) to keep the overflow comparisons and the
    // OR over all integrators off the integrand adders' path to the fault flag.
    always @(posedge i_clk) begin
        if (i_reset) o_over <= 1'b0;
        else         o_over <= i_iter & (|(over & checked));
    end
endmodule

`default_nettype wire
