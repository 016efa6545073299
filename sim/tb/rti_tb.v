// rti_tb — cycle-trace testbench of `ray_triangle_intersection` (SPEC §3),
// for Icarus (`iverilog -g2005`) and Verilator (`--binary --timing`).
// Plain Verilog-2005.
//
// Usage: +vectors=FILE (the stimulus) +out=FILE [+vcd=FILE (only when compiled with
// -DTB_TRACE)]. Written and read by `sim/rti_driver.rs`, whose native
// driver follows the same cycle rules, so the logs compare line for line.
//
// Stimulus file: one line per run of identical cycles, four hex fields
// `rst data_av_i data_i count`: drive these inputs for `count` (>= 1)
// consecutive cycles.
//
// Cycle n is the n-th clock period. In the middle of each period (falling
// edge) the outputs are sampled first, then the inputs for the rest of the
// period are set; the rising edge that ends period n samples them.
//
// Log (out FILE), decimal cycle numbers:
//   o <cycle> <done_o> <collision_o> <data_o>  outputs in a cycle where done_o
//                                              is high or any output changed
//                                              (data_o 8 hex; cycle 0 always)
//   e <cycle>                                  end of the run
`timescale 1ns / 1ps

module rti_tb;
    reg rst = 1'b0;
`include "rti_dut.vh"
`include "tb_files.vh"

    integer code, cycle, left;
    reg [31:0] v_data, v_count;
    reg [3:0] v_rst, v_av;
    reg prev_done, prev_col;
    reg [31:0] prev_data;
    reg eof;

    initial begin
        open_files;
        cycle = 0;
        left = 0;
        eof = 1'b0;
        while (!eof) begin
            @(negedge clk);
            // Sample the outputs of this cycle.
            // Case inequality (!==): an output going to x or z is a change
            // too, and is logged as such (the driver rejects non-0/1 values).
            if (cycle == 0 || done_o !== 1'b0 || done_o !== prev_done || collision_o !== prev_col
                || data_o !== prev_data) begin
                $fwrite(fout, "o %0d %0d %0d %08h\n", cycle, done_o, collision_o, data_o);
            end
            prev_done = done_o;
            prev_col = collision_o;
            prev_data = data_o;
            // Inputs for the rest of this cycle.
            if (left == 0) begin
                code = $fscanf(fin, "%h %h %h %h\n", v_rst, v_av, v_data, v_count);
                if (code == 4 && v_count != 0) begin
                    left = v_count;
                end else begin
                    eof = 1'b1;
                end
            end
            if (!eof) begin
                rst = (v_rst != 4'd0);
                data_av_i = (v_av != 4'd0);
                data_i = v_data;
                left = left - 1;
                cycle = cycle + 1;
            end
        end
        $fwrite(fout, "e %0d\n", cycle);
        $fclose(fout);
        $fclose(fin);
        $finish;
    end
endmodule
