// rti_req_tb — request testbench of `ray_triangle_intersection` (SPEC §3,
// §5), for Icarus (`iverilog -g2005`) and Verilator (`--binary --timing`).
// Plain Verilog-2005.
//
// Usage: +vectors=FILE +out=FILE [+timeout=N] [+vcd=FILE (with -DTB_TRACE)].
// FILE holds requests, 15 words of 8 hex digits each (the SPEC §5 vector
// format without comments). Each request is sent over the serial protocol
// back to back — one word per cycle, the start strobe, and the first word of
// the next request in the cycle after `done_o` — and answered with one line
// `<collision_o> <data_o as 8 hex digits> <latency>`, the SPEC §5 output
// format; latency counts cycles from the start strobe to `done_o`. A
// request with no `done_o` within the timeout (default 1000 cycles) is
// answered `x <cycle>` and ends the run.
//
// Inputs are set at the falling edge in the middle of each cycle, outputs
// sampled there before it, as in `rti_tb.v` and the native driver.
`timescale 1ns / 1ps

module rti_req_tb;
    reg rst = 1'b1;
`include "rti_dut.vh"
`include "tb_files.vh"

    integer code, k, cycle, strobe, timeout, waited;
    reg [31:0] word;
    reg [31:0] words [0:14];
    reg running;

    initial begin
        open_files;
        if (!$value$plusargs("timeout=%d", timeout)) begin
            timeout = 1000;
        end
        cycle = 0;
        // Cycle 0: reset.
        @(negedge clk);
        rst = 1'b1;
        @(negedge clk);
        cycle = 1;
        rst = 1'b0;
        running = 1'b1;
        while (running) begin
            code = 0;
            for (k = 0; k < 15; k = k + 1) begin
                if ($fscanf(fin, "%h", word) == 1) begin
                    words[k] = word;
                    code = code + 1;
                end
            end
            if (code != 15) begin
                running = 1'b0;
            end else begin
                for (k = 0; k < 15; k = k + 1) begin
                    data_av_i = 1'b1;
                    data_i = words[k];
                    @(negedge clk);
                    cycle = cycle + 1;
                end
                // Start strobe.
                strobe = cycle;
                data_av_i = 1'b1;
                data_i = 32'd0;
                @(negedge clk);
                cycle = cycle + 1;
                data_av_i = 1'b0;
                waited = 0;
                while (done_o !== 1'b1 && waited < timeout) begin
                    @(negedge clk);
                    cycle = cycle + 1;
                    waited = waited + 1;
                end
                if (done_o !== 1'b1) begin
                    $fwrite(fout, "x %0d\n", cycle);
                    running = 1'b0;
                end else begin
                    $fwrite(fout, "%0d %08h %0d\n", collision_o, data_o, cycle - strobe);
                    // The first word of the next request goes in the next cycle.
                    @(negedge clk);
                    cycle = cycle + 1;
                end
            end
        end
        $fclose(fout);
        $fclose(fin);
        $finish;
    end
endmodule
