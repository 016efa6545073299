// tb_files.vh — the preamble the file-driven testbenches share (fpu_tb,
// rti_tb, rti_req_tb), written once and
// `include`d in the body of each testbench module. Plain Verilog-2005.
//
// It declares the clock (`clk`, declared by the includer, toggles every
// 5 ns) and the files, and two tasks:
//   open_vcd    under -DTB_TRACE, dumps every variable into +vcd=FILE when
//               that plusarg is given;
//   open_files  reads +vectors=FILE (the input: requests, issues or the
//               cycle stimulus) into `fin` and creates +out=FILE as `fout`,
//               then calls open_vcd; a missing plusarg or a file it cannot
//               open ends the run with a message naming the testbench.
    always #5 clk <= ~clk;

    reg [1023:0] vec_path;
    reg [1023:0] out_path;
`ifdef TB_TRACE
    reg [1023:0] vcd_path;
`endif
    integer fin, fout;

    task open_vcd;
        begin
`ifdef TB_TRACE
            if ($value$plusargs("vcd=%s", vcd_path)) begin
                $dumpfile(vcd_path);
                $dumpvars;
            end
`endif
        end
    endtask

    task open_files;
        begin
            if (!$value$plusargs("vectors=%s", vec_path)) begin
                $display("%m: missing +vectors=FILE");
                $finish;
            end
            if (!$value$plusargs("out=%s", out_path)) begin
                $display("%m: missing +out=FILE");
                $finish;
            end
            open_vcd;
            fin = $fopen(vec_path, "r");
            if (fin == 0) begin
                $display("%m: cannot open %0s", vec_path);
                $finish;
            end
            fout = $fopen(out_path, "w");
            if (fout == 0) begin
                $display("%m: cannot create %0s", out_path);
                $finish;
            end
        end
    endtask
