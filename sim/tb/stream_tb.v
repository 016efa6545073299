// stream_tb — cycle-trace testbench of `ray_triangle_stream` (SPEC §3a), for
// Icarus (`iverilog -g2005`) and Verilator (`--binary --timing`). Plain
// Verilog-2005. Compile with -DSTREAM_W=W (the words per beat, default 1).
//
// Usage: +vectors=FILE (the stimulus) +out=FILE. Written and read by
// `sim/axis.rs`, which records the native run's inputs cycle by cycle and
// replays them here, so the logs compare line for line.
//
// Stimulus file: one line per run of identical cycles, hex fields
// `rst s_axis_tvalid m_axis_tready count s_axis_tdata`: drive these inputs for
// `count` (>= 1) consecutive cycles.
//
// Cycle n is the n-th clock period. In the middle of each period (falling
// edge) the inputs for the rest of the period are set, and 1 ns later the
// outputs are sampled (some depend on rst combinationally, as the native
// model samples them after settling its inputs); the rising edge that ends
// period n samples the inputs.
//
// Log (out FILE), decimal cycle numbers:
//   o <cycle> <s_axis_tready> <m_axis_tvalid> <m_axis_tdata>  outputs of a
//        cycle where any of them changed (tdata 16 hex; cycle 0 always)
//   e <cycle>                                                 end of the run
`timescale 1ns / 1ps
`ifndef STREAM_W
`define STREAM_W 1
`endif

module stream_tb;
    localparam TD = 32 * `STREAM_W;
    reg clk = 1'b0;
    reg rst = 1'b0;
    reg s_axis_tvalid = 1'b0;
    reg [TD-1:0] s_axis_tdata = {TD{1'b0}};
    reg m_axis_tready = 1'b0;
    wire s_axis_tready;
    wire m_axis_tvalid;
    wire [63:0] m_axis_tdata;
`include "tb_files.vh"

    ray_triangle_stream dut (
        .clk(clk), .rst(rst),
        .s_axis_tvalid(s_axis_tvalid), .s_axis_tready(s_axis_tready), .s_axis_tdata(s_axis_tdata),
        .m_axis_tvalid(m_axis_tvalid), .m_axis_tready(m_axis_tready), .m_axis_tdata(m_axis_tdata)
    );

    integer code, cycle, left;
    reg [31:0] v_count;
    reg [3:0] v_rst, v_valid, v_ready;
    reg [TD-1:0] v_data;
    reg prev_sr, prev_mv;
    reg [63:0] prev_md;
    reg eof;

    initial begin
        open_files;
        cycle = 0;
        left = 0;
        eof = 1'b0;
        while (!eof) begin
            @(negedge clk);
            if (left == 0) begin
                code = $fscanf(fin, "%h %h %h %h %h\n", v_rst, v_valid, v_ready, v_count, v_data);
                if (code == 5 && v_count != 0) begin
                    left = v_count;
                end else begin
                    eof = 1'b1;
                end
            end
            if (!eof) begin
                rst = (v_rst != 4'd0);
                s_axis_tvalid = (v_valid != 4'd0);
                m_axis_tready = (v_ready != 4'd0);
                s_axis_tdata = v_data;
                left = left - 1;
                // The outputs of this cycle, with its inputs applied.
                #1;
                if (cycle == 0 || s_axis_tready !== prev_sr || m_axis_tvalid !== prev_mv || m_axis_tdata !== prev_md) begin
                    $fwrite(fout, "o %0d %0d %0d %016h\n", cycle, s_axis_tready, m_axis_tvalid, m_axis_tdata);
                end
                prev_sr = s_axis_tready;
                prev_mv = m_axis_tvalid;
                prev_md = m_axis_tdata;
                cycle = cycle + 1;
            end
        end
        $fwrite(fout, "e %0d\n", cycle);
        $fclose(fout);
        $fclose(fin);
        $finish;
    end
endmodule
