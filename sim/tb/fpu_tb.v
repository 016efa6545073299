// fpu_tb — vector-file testbench of the `fpu` module (SPEC §4), for Icarus
// (`iverilog -g2005`) and Verilator (`--binary --timing`). Plain Verilog-2005.
//
// Usage: +vectors=FILE +out=FILE [+vcd=FILE (only when compiled with
// -DTB_TRACE)]. Run by `sim/fpu_bench.rs`, which writes FILE and reads the
// log; the Rust driver (`sim/fpu_driver.rs`) follows the same cycle-by-cycle
// rules (`sim/fpu_stream.rs`), so the logs compare line for line.
//
// Vector file: one line per step, five hex fields `mode gap op a b`:
//   mode 0  start when no operation is outstanding (in the cycle the last
//           outstanding `ready_o` is high, or later), after `gap` extra idle
//           cycles — the simple protocol of SPEC §4;
//   mode 1  start exactly `gap` (>= 1) cycles after the previous start — the
//           overlapped/pipelined use the FPU header documents;
//   mode 2  hold `rst` high for `gap` (>= 1) cycles, starting `a` (>= 1)
//           cycles after the previous start (op, b ignored).
//
// Cycle n is the n-th clock period after reset; everything is decided at
// the falling edge in the middle of the period: first the outputs are
// sampled, then the inputs for the rest of the period are set, and the
// rising edge that ends period n samples them. From the cycle after a
// start until the next start the operand inputs carry garbage (the host
// need not hold them).
//
// Log (out FILE), one line per event, cycle numbers in decimal:
//   r <cycle> <result> <flags>   ready_o was high (result 8 hex, flags 2 hex)
//   h <cycle> <result> <flags>   result_o/flags_o changed without ready_o
//   x <cycle>                    timeout: nothing came within TIMEOUT cycles
//   e <cycle> <starts> <readies> end of the run
`timescale 1ns / 1ps

module fpu_tb;
    localparam TIMEOUT = 64;   // cycles to wait for an outstanding result
    localparam DRAIN = 24;     // idle cycles after the last issue (catches late pulses)

    reg clk = 1'b0;
    reg rst = 1'b1;
    reg start_i = 1'b0;
    reg [2:0] op_i = 3'd0;
    reg [31:0] a_i = 32'd0;
    reg [31:0] b_i = 32'd0;
    wire [31:0] result_o;
    wire [4:0] flags_o;
    wire ready_o;

    fpu dut (
        .clk(clk), .rst(rst), .start_i(start_i), .op_i(op_i), .a_i(a_i), .b_i(b_i),
        .result_o(result_o), .flags_o(flags_o), .ready_o(ready_o)
    );

`include "tb_files.vh"

    integer code;
    integer cycle, starts, readies, last_start, wait_from, idle, rst_left;
    integer tot_starts, tot_readies;
    reg pending, done, rst_prev;
    reg [31:0] v_mode, v_gap, v_a, v_b;
    reg [2:0] v_op;
    reg [31:0] held_r;
    reg [4:0] held_f;

    // Reads the next issue into v_*; clears `pending` at the end of the file.
    task next_issue;
        begin
            code = $fscanf(fin, "%h %h %h %h %h\n", v_mode, v_gap, v_op, v_a, v_b);
            if (code == 5) begin
                pending = 1'b1;
            end else begin
                pending = 1'b0;
            end
        end
    endtask

    initial begin
        open_files;
        cycle = 0; starts = 0; readies = 0; last_start = 0; wait_from = 0;
        idle = 0; rst_left = 0; tot_starts = 0; tot_readies = 0; pending = 1'b0; done = 1'b0;
        rst_prev = 1'b1; held_r = 32'd0; held_f = 5'd0;
        next_issue;
        // Two reset cycles before cycle 1.
        @(negedge clk);
        @(negedge clk);
        rst = 1'b0;
        while (!done) begin
            @(negedge clk);
            cycle = cycle + 1;
            // ---- monitor: outputs of this cycle ----------------------------
            if (ready_o) begin
                readies = readies + 1;
                tot_readies = tot_readies + 1;
                $fwrite(fout, "r %0d %h %h\n", cycle, result_o, flags_o);
                held_r = result_o;
                held_f = flags_o;
            end else begin
                if (rst_prev) begin
                    // The edge that ended the previous cycle saw rst: the
                    // outputs must now be cleared.
                    held_r = 32'd0;
                    held_f = 5'd0;
                end
                if (result_o !== held_r || flags_o !== held_f) begin
                    $fwrite(fout, "h %0d %h %h\n", cycle, result_o, flags_o);
                    held_r = result_o;
                    held_f = flags_o;
                end
            end
            // ---- driver: inputs for the rest of this cycle ----------------
            if (start_i) begin
                // The cycle after a start: operands become garbage (and
                // stay so until the next start; constant inputs keep idle
                // cycles cheap to simulate).
                op_i = op_i ^ 3'b101;
                a_i = ~a_i;
                b_i = {b_i[30:0], b_i[31]} ^ 32'h5A5A_5A5A;
            end
            start_i = 1'b0;
            rst = 1'b0;
            if (rst_left > 0) begin
                rst = 1'b1;
                rst_left = rst_left - 1;
            end else if (pending) begin
                if (v_mode == 2) begin
                    if (cycle - last_start >= v_a) begin
                        rst = 1'b1;
                        rst_left = v_gap - 1;
                        starts = 0;
                        readies = 0;
                        wait_from = cycle;
                        next_issue;
                    end
                end else if (v_mode == 1) begin
                    if (cycle - last_start >= v_gap) begin
                        start_i = 1'b1;
                    end
                end else begin
                    if (readies < starts) begin
                        idle = 0;
                        if (cycle - wait_from > TIMEOUT) begin
                            $fwrite(fout, "x %0d\n", cycle);
                            done = 1'b1;
                        end
                    end else if (idle >= v_gap) begin
                        start_i = 1'b1;
                    end else begin
                        idle = idle + 1;
                    end
                end
                if (start_i) begin
                    op_i = v_op;
                    a_i = v_a;
                    b_i = v_b;
                    starts = starts + 1;
                    tot_starts = tot_starts + 1;
                    last_start = cycle;
                    wait_from = cycle;
                    idle = 0;
                    next_issue;
                end
            end else begin
                // Drain: wait for the outstanding results, then DRAIN idle cycles.
                if (readies < starts && cycle - wait_from > TIMEOUT) begin
                    $fwrite(fout, "x %0d\n", cycle);
                    done = 1'b1;
                end else if (cycle - last_start > DRAIN && cycle - wait_from > DRAIN
                             && readies >= starts) begin
                    done = 1'b1;
                end
            end
            rst_prev = rst;
        end
        $fwrite(fout, "e %0d %0d %0d\n", cycle, tot_starts, tot_readies);
        $fclose(fout);
        $fclose(fin);
        $finish;
    end
endmodule
