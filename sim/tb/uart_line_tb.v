// uart_line_tb — drives a board-pin design (`clk`, `uart_rx` in; `uart_tx`,
// `leds[7:0]` out) from a host program over a pipe, for Icarus
// (`iverilog -g2005`) and Verilator (`--binary --timing`). Plain
// Verilog-2005; the design's module name is the define `DUT`.
//
// Protocol (text lines; sim/uart_line.rs is the other end). The bench
// reads commands from standard input:
//   `<level> <n>`  hold uart_rx at <level> (0 or 1) for <n> clock cycles
//   `q`            (or end of input) finish
// and answers each command on standard output with one line
// `T <cycle> <uart_tx> <leds>` for every cycle in which an output differs
// from the cycle before, then `K <cycle>`. Cycle k is the state after the
// k-th rising edge: the inputs of a cycle are set before its edge, the
// outputs read 1 ns after it. Before the first command the bench reports
// the outputs of cycle 0 (before any edge) as `T 0 …`.
//
// +vcd=FILE (with -DTB_TRACE) dumps every signal.
`timescale 1ns / 1ps

module uart_line_tb;
    reg clk = 1'b0;
    reg uart_rx = 1'b1;
    wire uart_tx;
    wire [7:0] leds;

    `DUT dut (.clk(clk), .uart_rx(uart_rx), .uart_tx(uart_tx), .leds(leds));

`ifdef TB_TRACE
    reg [1023:0] vcd_path;
`endif
    integer fin, code, level, n, i;
    reg [63:0] cycle;
    reg last_tx;
    reg [7:0] last_leds;
    reg running;

    initial begin
`ifdef TB_TRACE
        if ($value$plusargs("vcd=%s", vcd_path)) begin
            $dumpfile(vcd_path);
            $dumpvars(0, uart_line_tb);
        end
`endif
        fin = $fopen("/dev/stdin", "r");
        if (fin == 0) begin
            $display("E cannot open standard input");
            $finish;
        end
        cycle = 0;
        #1;
        last_tx = uart_tx;
        last_leds = leds;
        $display("T 0 %0d %0d", uart_tx, leds);
        $fflush;
        running = 1'b1;
        while (running) begin
            code = $fscanf(fin, "%d %d", level, n);
            if (code != 2) begin
                running = 1'b0;
            end else begin
                uart_rx = (level != 0);
                for (i = 0; i < n; i = i + 1) begin
                    #4 clk = 1'b1;
                    #1;
                    cycle = cycle + 1;
                    if (uart_tx !== last_tx || leds !== last_leds) begin
                        $display("T %0d %0d %0d", cycle, uart_tx, leds);
                        last_tx = uart_tx;
                        last_leds = leds;
                    end
                    #4 clk = 1'b0;
                    #1;
                end
                $display("K %0d", cycle);
                $fflush;
            end
        end
        $finish;
    end
endmodule
