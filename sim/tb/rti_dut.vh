// rti_dut.vh — the accelerator under test as the request and the
// cycle-trace testbenches (rti_req_tb, rti_tb) both instantiate it: its
// ports (SPEC §3) as testbench signals and the instance `dut`, `include`d in
// the body of each. The includer declares `rst` with its own initial value.
    reg clk = 1'b0;
    reg data_av_i = 1'b0;
    reg [31:0] data_i = 32'd0;
    wire done_o;
    wire collision_o;
    wire [31:0] data_o;

    ray_triangle_intersection dut (
        .clk(clk), .rst(rst), .data_av_i(data_av_i), .data_i(data_i),
        .done_o(done_o), .collision_o(collision_o), .data_o(data_o)
    );
