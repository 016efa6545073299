

module ray_triangle_intersection(clk,rst,data_av_i,data_i,done_o,collision_o,data_o);
    
    // Module arguments
    input wire  clk;
    input wire  rst;
    input wire  data_av_i;
    input wire  [31:0] data_i;
    output reg  done_o;
    output reg  collision_o;
    output reg  [31:0] data_o;
    
    // Enums
    localparam State$Load = 0;
    localparam State$WaitStart = 1;
    localparam State$Run = 2;
    localparam State$Done = 3;
    
    // Stub signals
    reg  fpu$clk;
    reg  fpu$rst;
    reg  fpu$start_i;
    reg  [2:0] fpu$op_i;
    reg  [31:0] fpu$a_i;
    reg  [31:0] fpu$b_i;
    wire  [31:0] fpu$result_o;
    wire  [4:0] fpu$flags_o;
    wire  fpu$ready_o;
    reg  rf$clk;
    reg  [4:0] rf$ra_i;
    reg  [4:0] rf$rb_i;
    wire  [31:0] rf$rd_a_o;
    wire  [31:0] rf$rd_b_o;
    reg  rf$we_i;
    reg  [4:0] rf$wa_i;
    reg  [31:0] rf$wd_i;
    reg  [6:0] issue_rom$address;
    wire  [16:0] issue_rom$data;
    reg  [6:0] ctrl_rom$address;
    wire  [19:0] ctrl_rom$data;
    reg  [1:0] state$d;
    wire  [1:0] state$q;
    reg  state$clock;
    reg  [3:0] word$d;
    wire  [3:0] word$q;
    reg  word$clock;
    reg  [6:0] pc$d;
    wire  [6:0] pc$q;
    reg  pc$clock;
    reg  [3:0] miss$d;
    wire  [3:0] miss$q;
    reg  miss$clock;
    reg  done$d;
    wire  done$q;
    reg  done$clock;
    reg  collision$d;
    wire  collision$q;
    reg  collision$clock;
    reg  [31:0] data$d;
    wire  [31:0] data$q;
    reg  data$clock;
    
    // Local signals
    reg  issue;
    reg  [5:0] src_a;
    reg  [5:0] src_b;
    reg  [3:0] chk_mask;
    reg  [3:0] chk_group;
    reg  [3:0] exit_mask;
    reg  [3:0] miss_next;
    reg  [31:0] opa;
    reg  [31:0] opb;
    
    // Sub module instances
    ray_triangle_intersection__fpu fpu(
        .clk(fpu$clk),
        .rst(fpu$rst),
        .start_i(fpu$start_i),
        .op_i(fpu$op_i),
        .a_i(fpu$a_i),
        .b_i(fpu$b_i),
        .result_o(fpu$result_o),
        .flags_o(fpu$flags_o),
        .ready_o(fpu$ready_o)
    );
    ray_triangle_intersection__rf rf(
        .clk(rf$clk),
        .ra_i(rf$ra_i),
        .rb_i(rf$rb_i),
        .rd_a_o(rf$rd_a_o),
        .rd_b_o(rf$rd_b_o),
        .we_i(rf$we_i),
        .wa_i(rf$wa_i),
        .wd_i(rf$wd_i)
    );
    ray_triangle_intersection__issue_rom issue_rom(
        .address(issue_rom$address),
        .data(issue_rom$data)
    );
    ray_triangle_intersection__ctrl_rom ctrl_rom(
        .address(ctrl_rom$address),
        .data(ctrl_rom$data)
    );
    ray_triangle_intersection__state state(
        .d(state$d),
        .q(state$q),
        .clock(state$clock)
    );
    ray_triangle_intersection__word word(
        .d(word$d),
        .q(word$q),
        .clock(word$clock)
    );
    ray_triangle_intersection__pc pc(
        .d(pc$d),
        .q(pc$q),
        .clock(pc$clock)
    );
    ray_triangle_intersection__miss miss(
        .d(miss$d),
        .q(miss$q),
        .clock(miss$clock)
    );
    ray_triangle_intersection__done done(
        .d(done$d),
        .q(done$q),
        .clock(done$clock)
    );
    ray_triangle_intersection__collision collision(
        .d(collision$d),
        .q(collision$q),
        .clock(collision$clock)
    );
    ray_triangle_intersection__data data(
        .d(data$d),
        .q(data$q),
        .clock(data$clock)
    );
    
    // Update code
    always @(*) begin
        state$clock = clk;
        word$clock = clk;
        pc$clock = clk;
        miss$clock = clk;
        done$clock = clk;
        collision$clock = clk;
        data$clock = clk;
        state$d = state$q;
        word$d = word$q;
        pc$d = pc$q;
        miss$d = miss$q;
        done$d = done$q;
        collision$d = collision$q;
        data$d = data$q;
        fpu$clk = clk;
        fpu$rst = rst;
        rf$clk = clk;
        issue_rom$address = pc$q;
        ctrl_rom$address = pc$q;
        issue = issue_rom$data[32'h0];
        src_a = issue_rom$data[(32'h4)+:(6)];
        src_b = issue_rom$data[(32'hb)+:(6)];
        chk_mask = ctrl_rom$data[(32'h6)+:(4)];
        chk_group = ctrl_rom$data[(32'ha)+:(4)];
        exit_mask = ctrl_rom$data[(32'h10)+:(4)];
        rf$ra_i = src_a[(32'h0)+:(5)];
        rf$rb_i = src_b[(32'h0)+:(5)];
        opa = rf$rd_a_o;
        if (src_a == 32'h20) begin
            opa = 32'h0;
        end
        else if (src_a == 32'h21) begin
            opa = 32'h3f800000;
        end
        else if (src_a == 32'h22) begin
            opa = 32'h33d6bf95;
        end
        else if (src_a == 32'h23) begin
            opa = fpu$result_o;
        end
        if (issue_rom$data[32'ha]) begin
            opa = opa & 32'h7fffffff;
        end
        opb = rf$rd_b_o;
        if (src_b == 32'h20) begin
            opb = 32'h0;
        end
        else if (src_b == 32'h21) begin
            opb = 32'h3f800000;
        end
        else if (src_b == 32'h22) begin
            opb = 32'h33d6bf95;
        end
        else if (src_b == 32'h23) begin
            opb = fpu$result_o;
        end
        fpu$a_i = opa;
        fpu$b_i = opb;
        fpu$op_i = issue_rom$data[(32'h1)+:(3)];
        fpu$start_i = 1'b0;
        miss_next = miss$q;
        if (|(fpu$result_o[(32'h0)+:(4)] & chk_mask)) begin
            miss_next = miss$q | chk_group;
        end
        rf$we_i = 1'b0;
        rf$wa_i = ctrl_rom$data[(32'h1)+:(5)];
        rf$wd_i = fpu$result_o;
        done$d = 1'b0;
        case (state$q)
            State$Load:
                begin
                    rf$wa_i = ((word$q) & 5'h1f);
                    rf$wd_i = data_i;
                    if (data_av_i) begin
                        rf$we_i = 1'b1;
                        if (word$q == 32'he) begin
                            word$d = 32'h0;
                            state$d = State$WaitStart;
                        end
                        else begin
                            word$d = word$q + 32'h1;
                        end
                    end
                end
            State$WaitStart:
                begin
                    if (data_av_i) begin
                        fpu$start_i = issue;
                        miss$d = 32'h0;
                        pc$d = 32'h1;
                        state$d = State$Run;
                    end
                end
            State$Run:
                begin
                    fpu$start_i = issue;
                    rf$we_i = ctrl_rom$data[32'h0];
                    miss$d = miss_next;
                    pc$d = pc$q + 32'h1;
                    if (ctrl_rom$data[32'he] & |(miss_next & exit_mask)) begin
                        done$d = 1'b1;
                        collision$d = 1'b0;
                        data$d = 32'h7f800000;
                        pc$d = 32'h0;
                        state$d = State$Done;
                    end
                    else if (ctrl_rom$data[32'hf]) begin
                        done$d = 1'b1;
                        collision$d = 1'b1;
                        data$d = rf$rd_a_o;
                        pc$d = 32'h0;
                        state$d = State$Done;
                    end
                end
            State$Done:
                begin
                    state$d = State$Load;
                end
            default:
                begin
                    pc$d = 32'h0;
                    state$d = State$Load;
                end
        endcase
        if (rst) begin
            state$d = State$Load;
            word$d = 32'h0;
            pc$d = 32'h0;
            miss$d = 32'h0;
            done$d = 1'b0;
            collision$d = 1'b0;
            data$d = 32'h0;
        end
        done_o = done$q;
        collision_o = collision$q;
        data_o = data$q;
    end
    
endmodule // ray_triangle_intersection


module ray_triangle_intersection__collision(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__collision


module ray_triangle_intersection__ctrl_rom(address,data);
    
    // Module arguments
    input wire  [6:0] address;
    output reg  [19:0] data;
    
    // Update code (custom)
    always @*
    case (address)
        7'b0: data = 20'h0;
      7'b1: data = 20'h0;
      7'b10: data = 20'h0;
      7'b11: data = 20'h19;
      7'b100: data = 20'h1b;
      7'b101: data = 20'h1d;
      7'b110: data = 20'h1f;
      7'b111: data = 20'h13;
      7'b1000: data = 20'h0;
      7'b1001: data = 20'h13;
      7'b1010: data = 20'h15;
      7'b1011: data = 20'h21;
      7'b1100: data = 20'h0;
      7'b1101: data = 20'h1f;
      7'b1110: data = 20'h17;
      7'b1111: data = 20'h23;
      7'b10000: data = 20'h0;
      7'b10001: data = 20'h5;
      7'b10010: data = 20'h0;
      7'b10011: data = 20'h11;
      7'b10100: data = 20'h11;
      7'b10101: data = 20'h3;
      7'b10110: data = 20'h0;
      7'b10111: data = 20'h1;
      7'b11000: data = 20'h3;
      7'b11001: data = 20'hd;
      7'b11010: data = 20'hf;
      7'b11011: data = 20'hd;
      7'b11100: data = 20'h14440;
      7'b11101: data = 20'h0;
      7'b11110: data = 20'h0;
      7'b11111: data = 20'h3;
      7'b100000: data = 20'h0;
      7'b100001: data = 20'h1;
      7'b100010: data = 20'hd;
      7'b100011: data = 20'h5;
      7'b100100: data = 20'h1;
      7'b100101: data = 20'h0;
      7'b100110: data = 20'h3;
      7'b100111: data = 20'h1;
      7'b101000: data = 20'h3;
      7'b101001: data = 20'h5;
      7'b101010: data = 20'h7;
      7'b101011: data = 20'hd;
      7'b101100: data = 20'hf;
      7'b101101: data = 20'h840;
      7'b101110: data = 20'h34900;
      7'b101111: data = 20'h0;
      7'b110000: data = 20'h0;
      7'b110001: data = 20'h0;
      7'b110010: data = 20'h3;
      7'b110011: data = 20'h1;
      7'b110100: data = 20'h0;
      7'b110101: data = 20'h0;
      7'b110110: data = 20'h1;
      7'b110111: data = 20'h0;
      7'b111000: data = 20'h0;
      7'b111001: data = 20'h0;
      7'b111010: data = 20'h1;
      7'b111011: data = 20'h1;
      7'b111100: data = 20'h1040;
      7'b111101: data = 20'h0;
      7'b111110: data = 20'h75100;
      7'b111111: data = 20'h1;
      7'b1000000: data = 20'hfe2c0;
      default: data = 20'h0;
    endcase
            
endmodule // ray_triangle_intersection__ctrl_rom


module ray_triangle_intersection__data(d,q,clock);
    
    // Module arguments
    input wire  [31:0] d;
    output reg  [31:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 32'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__data


module ray_triangle_intersection__done(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__done


module ray_triangle_intersection__fpu(clk,rst,start_i,op_i,a_i,b_i,result_o,flags_o,ready_o);
    
    // Module arguments
    input wire  clk;
    input wire  rst;
    input wire  start_i;
    input wire  [2:0] op_i;
    input wire  [31:0] a_i;
    input wire  [31:0] b_i;
    output reg  [31:0] result_o;
    output reg  [4:0] flags_o;
    output reg  ready_o;
    
    // Stub signals
    reg  [31:0] ua$x_i;
    wire  ua$sign_o;
    wire  [9:0] ua$exp_o;
    wire  [23:0] ua$sig_o;
    wire  ua$zero_o;
    wire  ua$inf_o;
    wire  ua$nan_o;
    wire  ua$snan_o;
    reg  [31:0] ub$x_i;
    wire  ub$sign_o;
    wire  [9:0] ub$exp_o;
    wire  [23:0] ub$sig_o;
    wire  ub$zero_o;
    wire  ub$inf_o;
    wire  ub$nan_o;
    wire  ub$snan_o;
    reg  [31:0] cmp$a_i;
    reg  [31:0] cmp$b_i;
    wire  [31:0] cmp$result_o;
    wire  cmp$nv_o;
    reg  [2:0] special$op_i;
    reg  [31:0] special$a_i;
    reg  [31:0] special$b_i;
    reg  special$a_zero_i;
    reg  special$a_inf_i;
    reg  special$a_nan_i;
    reg  special$a_snan_i;
    reg  special$b_zero_i;
    reg  special$b_inf_i;
    reg  special$b_nan_i;
    reg  special$b_snan_i;
    wire  special$sp_o;
    wire  [31:0] special$bits_o;
    wire  [4:0] special$flags_o;
    reg  add$a_sign_i;
    reg  [9:0] add$a_exp_i;
    reg  [23:0] add$a_sig_i;
    reg  add$b_sign_i;
    reg  [9:0] add$b_exp_i;
    reg  [23:0] add$b_sig_i;
    wire  add$sign_o;
    wire  [9:0] add$exp_o;
    wire  [27:0] add$sig_o;
    reg  mul$a_sign_i;
    reg  [9:0] mul$a_exp_i;
    reg  [23:0] mul$a_sig_i;
    reg  mul$b_sign_i;
    reg  [9:0] mul$b_exp_i;
    reg  [23:0] mul$b_sig_i;
    wire  mul$sign_o;
    wire  [9:0] mul$exp_o;
    wire  [27:0] mul$sig_o;
    reg  div$clk;
    reg  div$rst;
    reg  div$start_i;
    reg  [23:0] div$a_sig_i;
    reg  [23:0] div$b_sig_i;
    reg  div$sign_i;
    reg  [9:0] div$exp_i;
    reg  div$sp_i;
    reg  [31:0] div$sp_bits_i;
    reg  [4:0] div$sp_flags_i;
    wire  div$busy_o;
    wire  div$done_o;
    wire  div$sign_o;
    wire  [9:0] div$exp_o;
    wire  [27:0] div$sig_o;
    wire  div$sp_o;
    wire  [31:0] div$sp_bits_o;
    wire  [4:0] div$sp_flags_o;
    reg  round$sign_i;
    reg  [9:0] round$exp_i;
    reg  [27:0] round$sig_i;
    reg  round$sp_i;
    reg  [31:0] round$sp_bits_i;
    reg  [4:0] round$sp_flags_i;
    wire  [31:0] round$result_o;
    wire  [4:0] round$flags_o;
    reg  s1_valid$d;
    wire  s1_valid$q;
    reg  s1_valid$clock;
    reg  [1:0] s1_op$d;
    wire  [1:0] s1_op$q;
    reg  s1_op$clock;
    reg  s1_a_sign$d;
    wire  s1_a_sign$q;
    reg  s1_a_sign$clock;
    reg  [9:0] s1_a_exp$d;
    wire  [9:0] s1_a_exp$q;
    reg  s1_a_exp$clock;
    reg  [23:0] s1_a_sig$d;
    wire  [23:0] s1_a_sig$q;
    reg  s1_a_sig$clock;
    reg  s1_b_sign$d;
    wire  s1_b_sign$q;
    reg  s1_b_sign$clock;
    reg  [9:0] s1_b_exp$d;
    wire  [9:0] s1_b_exp$q;
    reg  s1_b_exp$clock;
    reg  [23:0] s1_b_sig$d;
    wire  [23:0] s1_b_sig$q;
    reg  s1_b_sig$clock;
    reg  s1_sp$d;
    wire  s1_sp$q;
    reg  s1_sp$clock;
    reg  [31:0] s1_sp_bits$d;
    wire  [31:0] s1_sp_bits$q;
    reg  s1_sp_bits$clock;
    reg  [4:0] s1_sp_flags$d;
    wire  [4:0] s1_sp_flags$q;
    reg  s1_sp_flags$clock;
    reg  s2_valid$d;
    wire  s2_valid$q;
    reg  s2_valid$clock;
    reg  s2_sign$d;
    wire  s2_sign$q;
    reg  s2_sign$clock;
    reg  [9:0] s2_exp$d;
    wire  [9:0] s2_exp$q;
    reg  s2_exp$clock;
    reg  [27:0] s2_sig$d;
    wire  [27:0] s2_sig$q;
    reg  s2_sig$clock;
    reg  s2_sp$d;
    wire  s2_sp$q;
    reg  s2_sp$clock;
    reg  [31:0] s2_sp_bits$d;
    wire  [31:0] s2_sp_bits$q;
    reg  s2_sp_bits$clock;
    reg  [4:0] s2_sp_flags$d;
    wire  [4:0] s2_sp_flags$q;
    reg  s2_sp_flags$clock;
    reg  [31:0] result$d;
    wire  [31:0] result$q;
    reg  result$clock;
    reg  [4:0] flags$d;
    wire  [4:0] flags$q;
    reg  flags$clock;
    reg  ready$d;
    wire  ready$q;
    reg  ready$clock;
    
    // Local signals
    reg  [31:0] b_eff;
    
    // Sub module instances
    ray_triangle_intersection__fpu__ua ua(
        .x_i(ua$x_i),
        .sign_o(ua$sign_o),
        .exp_o(ua$exp_o),
        .sig_o(ua$sig_o),
        .zero_o(ua$zero_o),
        .inf_o(ua$inf_o),
        .nan_o(ua$nan_o),
        .snan_o(ua$snan_o)
    );
    ray_triangle_intersection__fpu__ub ub(
        .x_i(ub$x_i),
        .sign_o(ub$sign_o),
        .exp_o(ub$exp_o),
        .sig_o(ub$sig_o),
        .zero_o(ub$zero_o),
        .inf_o(ub$inf_o),
        .nan_o(ub$nan_o),
        .snan_o(ub$snan_o)
    );
    ray_triangle_intersection__fpu__cmp cmp(
        .a_i(cmp$a_i),
        .b_i(cmp$b_i),
        .result_o(cmp$result_o),
        .nv_o(cmp$nv_o)
    );
    ray_triangle_intersection__fpu__special special(
        .op_i(special$op_i),
        .a_i(special$a_i),
        .b_i(special$b_i),
        .a_zero_i(special$a_zero_i),
        .a_inf_i(special$a_inf_i),
        .a_nan_i(special$a_nan_i),
        .a_snan_i(special$a_snan_i),
        .b_zero_i(special$b_zero_i),
        .b_inf_i(special$b_inf_i),
        .b_nan_i(special$b_nan_i),
        .b_snan_i(special$b_snan_i),
        .sp_o(special$sp_o),
        .bits_o(special$bits_o),
        .flags_o(special$flags_o)
    );
    ray_triangle_intersection__fpu__add add(
        .a_sign_i(add$a_sign_i),
        .a_exp_i(add$a_exp_i),
        .a_sig_i(add$a_sig_i),
        .b_sign_i(add$b_sign_i),
        .b_exp_i(add$b_exp_i),
        .b_sig_i(add$b_sig_i),
        .sign_o(add$sign_o),
        .exp_o(add$exp_o),
        .sig_o(add$sig_o)
    );
    ray_triangle_intersection__fpu__mul mul(
        .a_sign_i(mul$a_sign_i),
        .a_exp_i(mul$a_exp_i),
        .a_sig_i(mul$a_sig_i),
        .b_sign_i(mul$b_sign_i),
        .b_exp_i(mul$b_exp_i),
        .b_sig_i(mul$b_sig_i),
        .sign_o(mul$sign_o),
        .exp_o(mul$exp_o),
        .sig_o(mul$sig_o)
    );
    ray_triangle_intersection__fpu__div div(
        .clk(div$clk),
        .rst(div$rst),
        .start_i(div$start_i),
        .a_sig_i(div$a_sig_i),
        .b_sig_i(div$b_sig_i),
        .sign_i(div$sign_i),
        .exp_i(div$exp_i),
        .sp_i(div$sp_i),
        .sp_bits_i(div$sp_bits_i),
        .sp_flags_i(div$sp_flags_i),
        .busy_o(div$busy_o),
        .done_o(div$done_o),
        .sign_o(div$sign_o),
        .exp_o(div$exp_o),
        .sig_o(div$sig_o),
        .sp_o(div$sp_o),
        .sp_bits_o(div$sp_bits_o),
        .sp_flags_o(div$sp_flags_o)
    );
    ray_triangle_intersection__fpu__round round(
        .sign_i(round$sign_i),
        .exp_i(round$exp_i),
        .sig_i(round$sig_i),
        .sp_i(round$sp_i),
        .sp_bits_i(round$sp_bits_i),
        .sp_flags_i(round$sp_flags_i),
        .result_o(round$result_o),
        .flags_o(round$flags_o)
    );
    ray_triangle_intersection__fpu__s1_valid s1_valid(
        .d(s1_valid$d),
        .q(s1_valid$q),
        .clock(s1_valid$clock)
    );
    ray_triangle_intersection__fpu__s1_op s1_op(
        .d(s1_op$d),
        .q(s1_op$q),
        .clock(s1_op$clock)
    );
    ray_triangle_intersection__fpu__s1_a_sign s1_a_sign(
        .d(s1_a_sign$d),
        .q(s1_a_sign$q),
        .clock(s1_a_sign$clock)
    );
    ray_triangle_intersection__fpu__s1_a_exp s1_a_exp(
        .d(s1_a_exp$d),
        .q(s1_a_exp$q),
        .clock(s1_a_exp$clock)
    );
    ray_triangle_intersection__fpu__s1_a_sig s1_a_sig(
        .d(s1_a_sig$d),
        .q(s1_a_sig$q),
        .clock(s1_a_sig$clock)
    );
    ray_triangle_intersection__fpu__s1_b_sign s1_b_sign(
        .d(s1_b_sign$d),
        .q(s1_b_sign$q),
        .clock(s1_b_sign$clock)
    );
    ray_triangle_intersection__fpu__s1_b_exp s1_b_exp(
        .d(s1_b_exp$d),
        .q(s1_b_exp$q),
        .clock(s1_b_exp$clock)
    );
    ray_triangle_intersection__fpu__s1_b_sig s1_b_sig(
        .d(s1_b_sig$d),
        .q(s1_b_sig$q),
        .clock(s1_b_sig$clock)
    );
    ray_triangle_intersection__fpu__s1_sp s1_sp(
        .d(s1_sp$d),
        .q(s1_sp$q),
        .clock(s1_sp$clock)
    );
    ray_triangle_intersection__fpu__s1_sp_bits s1_sp_bits(
        .d(s1_sp_bits$d),
        .q(s1_sp_bits$q),
        .clock(s1_sp_bits$clock)
    );
    ray_triangle_intersection__fpu__s1_sp_flags s1_sp_flags(
        .d(s1_sp_flags$d),
        .q(s1_sp_flags$q),
        .clock(s1_sp_flags$clock)
    );
    ray_triangle_intersection__fpu__s2_valid s2_valid(
        .d(s2_valid$d),
        .q(s2_valid$q),
        .clock(s2_valid$clock)
    );
    ray_triangle_intersection__fpu__s2_sign s2_sign(
        .d(s2_sign$d),
        .q(s2_sign$q),
        .clock(s2_sign$clock)
    );
    ray_triangle_intersection__fpu__s2_exp s2_exp(
        .d(s2_exp$d),
        .q(s2_exp$q),
        .clock(s2_exp$clock)
    );
    ray_triangle_intersection__fpu__s2_sig s2_sig(
        .d(s2_sig$d),
        .q(s2_sig$q),
        .clock(s2_sig$clock)
    );
    ray_triangle_intersection__fpu__s2_sp s2_sp(
        .d(s2_sp$d),
        .q(s2_sp$q),
        .clock(s2_sp$clock)
    );
    ray_triangle_intersection__fpu__s2_sp_bits s2_sp_bits(
        .d(s2_sp_bits$d),
        .q(s2_sp_bits$q),
        .clock(s2_sp_bits$clock)
    );
    ray_triangle_intersection__fpu__s2_sp_flags s2_sp_flags(
        .d(s2_sp_flags$d),
        .q(s2_sp_flags$q),
        .clock(s2_sp_flags$clock)
    );
    ray_triangle_intersection__fpu__result result(
        .d(result$d),
        .q(result$q),
        .clock(result$clock)
    );
    ray_triangle_intersection__fpu__flags flags(
        .d(flags$d),
        .q(flags$q),
        .clock(flags$clock)
    );
    ray_triangle_intersection__fpu__ready ready(
        .d(ready$d),
        .q(ready$q),
        .clock(ready$clock)
    );
    
    // Update code
    always @(*) begin
        s1_valid$clock = clk;
        s1_op$clock = clk;
        s1_a_sign$clock = clk;
        s1_a_exp$clock = clk;
        s1_a_sig$clock = clk;
        s1_b_sign$clock = clk;
        s1_b_exp$clock = clk;
        s1_b_sig$clock = clk;
        s1_sp$clock = clk;
        s1_sp_bits$clock = clk;
        s1_sp_flags$clock = clk;
        s2_valid$clock = clk;
        s2_sign$clock = clk;
        s2_exp$clock = clk;
        s2_sig$clock = clk;
        s2_sp$clock = clk;
        s2_sp_bits$clock = clk;
        s2_sp_flags$clock = clk;
        result$clock = clk;
        flags$clock = clk;
        ready$clock = clk;
        s1_valid$d = s1_valid$q;
        s1_op$d = s1_op$q;
        s1_a_sign$d = s1_a_sign$q;
        s1_a_exp$d = s1_a_exp$q;
        s1_a_sig$d = s1_a_sig$q;
        s1_b_sign$d = s1_b_sign$q;
        s1_b_exp$d = s1_b_exp$q;
        s1_b_sig$d = s1_b_sig$q;
        s1_sp$d = s1_sp$q;
        s1_sp_bits$d = s1_sp_bits$q;
        s1_sp_flags$d = s1_sp_flags$q;
        s2_valid$d = s2_valid$q;
        s2_sign$d = s2_sign$q;
        s2_exp$d = s2_exp$q;
        s2_sig$d = s2_sig$q;
        s2_sp$d = s2_sp$q;
        s2_sp_bits$d = s2_sp_bits$q;
        s2_sp_flags$d = s2_sp_flags$q;
        result$d = result$q;
        flags$d = flags$q;
        ready$d = ready$q;
        div$clk = clk;
        div$rst = rst;
        b_eff = b_i;
        if (op_i == 32'h1) begin
            b_eff = b_i ^ 64'h80000000;
        end
        ua$x_i = a_i;
        ub$x_i = b_eff;
        cmp$a_i = a_i;
        cmp$b_i = b_i;
        special$op_i = op_i;
        special$a_i = a_i;
        special$b_i = b_eff;
        special$a_zero_i = ua$zero_o;
        special$a_inf_i = ua$inf_o;
        special$a_nan_i = ua$nan_o;
        special$a_snan_i = ua$snan_o;
        special$b_zero_i = ub$zero_o;
        special$b_inf_i = ub$inf_o;
        special$b_nan_i = ub$nan_o;
        special$b_snan_i = ub$snan_o;
        s1_valid$d = start_i & (op_i < 32'h4);
        if (start_i) begin
            s1_op$d = op_i[(32'h0)+:(2)];
            s1_a_sign$d = ua$sign_o;
            s1_a_exp$d = ua$exp_o;
            s1_a_sig$d = ua$sig_o;
            s1_b_sign$d = ub$sign_o;
            s1_b_exp$d = ub$exp_o;
            s1_b_sig$d = ub$sig_o;
            s1_sp$d = special$sp_o;
            s1_sp_bits$d = special$bits_o;
            s1_sp_flags$d = special$flags_o;
        end
        add$a_sign_i = s1_a_sign$q;
        add$a_exp_i = s1_a_exp$q;
        add$a_sig_i = s1_a_sig$q;
        add$b_sign_i = s1_b_sign$q;
        add$b_exp_i = s1_b_exp$q;
        add$b_sig_i = s1_b_sig$q;
        mul$a_sign_i = s1_a_sign$q;
        mul$a_exp_i = s1_a_exp$q;
        mul$a_sig_i = s1_a_sig$q;
        mul$b_sign_i = s1_b_sign$q;
        mul$b_exp_i = s1_b_exp$q;
        mul$b_sig_i = s1_b_sig$q;
        div$start_i = s1_valid$q & (s1_op$q == 32'h3);
        div$a_sig_i = s1_a_sig$q;
        div$b_sig_i = s1_b_sig$q;
        div$sign_i = s1_a_sign$q ^ s1_b_sign$q;
        div$exp_i = s1_a_exp$q - s1_b_exp$q + 32'h7e;
        div$sp_i = s1_sp$q;
        div$sp_bits_i = s1_sp_bits$q;
        div$sp_flags_i = s1_sp_flags$q;
        s2_valid$d = 1'b0;
        if (s1_valid$q & (s1_op$q != 32'h3)) begin
            s2_valid$d = 1'b1;
            s2_sp$d = s1_sp$q;
            s2_sp_bits$d = s1_sp_bits$q;
            s2_sp_flags$d = s1_sp_flags$q;
            if (s1_op$q == 32'h2) begin
                s2_sign$d = mul$sign_o;
                s2_exp$d = mul$exp_o;
                s2_sig$d = mul$sig_o;
            end
            else begin
                s2_sign$d = add$sign_o;
                s2_exp$d = add$exp_o;
                s2_sig$d = add$sig_o;
            end
        end
        else if (div$done_o) begin
            s2_valid$d = 1'b1;
            s2_sp$d = div$sp_o;
            s2_sp_bits$d = div$sp_bits_o;
            s2_sp_flags$d = div$sp_flags_o;
            s2_sign$d = div$sign_o;
            s2_exp$d = div$exp_o;
            s2_sig$d = div$sig_o;
        end
        round$sign_i = s2_sign$q;
        round$exp_i = s2_exp$q;
        round$sig_i = s2_sig$q;
        round$sp_i = s2_sp$q;
        round$sp_bits_i = s2_sp_bits$q;
        round$sp_flags_i = s2_sp_flags$q;
        ready$d = 1'b0;
        if (s2_valid$q) begin
            ready$d = 1'b1;
            result$d = round$result_o;
            flags$d = round$flags_o;
        end
        else if (start_i & (op_i >= 32'h4)) begin
            ready$d = 1'b1;
            result$d = 32'h7fc00000;
            flags$d = 32'h10;
            if (op_i == 32'h4) begin
                result$d = cmp$result_o;
                flags$d = 32'h0;
                if (cmp$nv_o) begin
                    flags$d = 32'h10;
                end
            end
        end
        if (rst) begin
            s1_valid$d = 1'b0;
            s2_valid$d = 1'b0;
            ready$d = 1'b0;
            result$d = 32'h0;
            flags$d = 32'h0;
        end
        result_o = result$q;
        flags_o = flags$q;
        ready_o = ready$q;
    end
    
endmodule // ray_triangle_intersection__fpu


module ray_triangle_intersection__fpu__add(a_sign_i,a_exp_i,a_sig_i,b_sign_i,b_exp_i,b_sig_i,sign_o,exp_o,sig_o);
    
    // Module arguments
    input wire  a_sign_i;
    input wire  [9:0] a_exp_i;
    input wire  [23:0] a_sig_i;
    input wire  b_sign_i;
    input wire  [9:0] b_exp_i;
    input wire  [23:0] b_sig_i;
    output reg  sign_o;
    output reg  [9:0] exp_o;
    output reg  [27:0] sig_o;
    
    // Local signals
    reg  [9:0] d;
    reg  [9:0] nd;
    reg  swap;
    reg  [9:0] shift;
    reg  [4:0] sh;
    reg  [31:0] greater;
    reg  [31:0] lesser;
    reg  [31:0] aligned;
    reg  [31:0] mask;
    reg  [31:0] sum;
    
    // Update code
    always @(*) begin
        d = a_exp_i - b_exp_i;
        nd = b_exp_i - a_exp_i;
        swap = d[32'h9] | (~|d & (a_sig_i < b_sig_i));
        greater = ((a_sig_i) & 32'hffffffff) << 32'h3;
        lesser = ((b_sig_i) & 32'hffffffff) << 32'h3;
        shift = d;
        sign_o = a_sign_i;
        exp_o = a_exp_i;
        if (swap) begin
            greater = ((b_sig_i) & 32'hffffffff) << 32'h3;
            lesser = ((a_sig_i) & 32'hffffffff) << 32'h3;
            shift = nd;
            sign_o = b_sign_i;
            exp_o = b_exp_i;
        end
        sh = shift[(32'h0)+:(5)];
        if (|shift[(32'h5)+:(5)]) begin
            sh = 32'h1f;
        end
        mask = ~(((64'hffffffff) & 32'hffffffff) << sh);
        aligned = lesser >> sh;
        if (|(lesser & mask)) begin
            aligned = aligned | 32'h1;
        end
        if (a_sign_i == b_sign_i) begin
            sum = greater + aligned;
        end
        else begin
            sum = greater - aligned;
        end
        sig_o = sum[(32'h0)+:(28)];
        if (~|sum) begin
            sign_o = 1'b0;
        end
    end
    
endmodule // ray_triangle_intersection__fpu__add


module ray_triangle_intersection__fpu__cmp(a_i,b_i,result_o,nv_o);
    
    // Module arguments
    input wire  [31:0] a_i;
    input wire  [31:0] b_i;
    output reg  [31:0] result_o;
    output reg  nv_o;
    
    // Local signals
    reg  a_nan;
    reg  b_nan;
    reg  a_snan;
    reg  b_snan;
    reg  [30:0] a_mag;
    reg  [30:0] b_mag;
    reg  both_zero;
    reg  mag_lt;
    reg  mag_gt;
    reg  lt;
    reg  eq;
    
    // Update code
    always @(*) begin
        a_mag = a_i[(32'h0)+:(31)];
        b_mag = b_i[(32'h0)+:(31)];
        a_nan = &a_i[(32'h17)+:(8)] & |a_i[(32'h0)+:(23)];
        b_nan = &b_i[(32'h17)+:(8)] & |b_i[(32'h0)+:(23)];
        a_snan = a_nan & ~a_i[32'h16];
        b_snan = b_nan & ~b_i[32'h16];
        both_zero = ~|a_mag & ~|b_mag;
        mag_lt = a_mag < b_mag;
        mag_gt = b_mag < a_mag;
        eq = both_zero | (a_i == b_i);
        lt = 1'b0;
        if (~both_zero) begin
            if (a_i[32'h1f] != b_i[32'h1f]) begin
                lt = a_i[32'h1f];
            end
            else if (a_i[32'h1f]) begin
                lt = mag_gt;
            end
            else begin
                lt = mag_lt;
            end
        end
        result_o = 32'h0;
        if (a_nan | b_nan) begin
            result_o = 32'h8;
        end
        else if (eq) begin
            result_o = 32'h2;
        end
        else if (lt) begin
            result_o = 32'h1;
        end
        else begin
            result_o = 32'h4;
        end
        nv_o = a_snan | b_snan;
    end
    
endmodule // ray_triangle_intersection__fpu__cmp


module ray_triangle_intersection__fpu__div(clk,rst,start_i,a_sig_i,b_sig_i,sign_i,exp_i,sp_i,sp_bits_i,sp_flags_i,busy_o,done_o,sign_o,exp_o,sig_o,sp_o,sp_bits_o,sp_flags_o);
    
    // Module arguments
    input wire  clk;
    input wire  rst;
    input wire  start_i;
    input wire  [23:0] a_sig_i;
    input wire  [23:0] b_sig_i;
    input wire  sign_i;
    input wire  [9:0] exp_i;
    input wire  sp_i;
    input wire  [31:0] sp_bits_i;
    input wire  [4:0] sp_flags_i;
    output reg  busy_o;
    output reg  done_o;
    output reg  sign_o;
    output reg  [9:0] exp_o;
    output reg  [27:0] sig_o;
    output reg  sp_o;
    output reg  [31:0] sp_bits_o;
    output reg  [4:0] sp_flags_o;
    
    // Stub signals
    reg  busy$d;
    wire  busy$q;
    reg  busy$clock;
    reg  [3:0] cnt$d;
    wire  [3:0] cnt$q;
    reg  cnt$clock;
    reg  [25:0] rem$d;
    wire  [25:0] rem$q;
    reg  rem$clock;
    reg  [25:0] dvs$d;
    wire  [25:0] dvs$q;
    reg  dvs$clock;
    reg  [27:0] quo$d;
    wire  [27:0] quo$q;
    reg  quo$clock;
    reg  sign$d;
    wire  sign$q;
    reg  sign$clock;
    reg  [9:0] exp$d;
    wire  [9:0] exp$q;
    reg  exp$clock;
    reg  sp$d;
    wire  sp$q;
    reg  sp$clock;
    reg  [31:0] sp_bits$d;
    wire  [31:0] sp_bits$q;
    reg  sp_bits$clock;
    reg  [4:0] sp_flags$d;
    wire  [4:0] sp_flags$q;
    reg  sp_flags$clock;
    
    // Local signals
    reg  [25:0] r_in;
    reg  [25:0] d_in;
    reg  [27:0] q_in;
    reg  q1;
    reg  q2;
    reg  [25:0] r1;
    reg  [25:0] r2;
    reg  [27:0] q_next;
    
    // Sub module instances
    ray_triangle_intersection__fpu__div__busy busy(
        .d(busy$d),
        .q(busy$q),
        .clock(busy$clock)
    );
    ray_triangle_intersection__fpu__div__cnt cnt(
        .d(cnt$d),
        .q(cnt$q),
        .clock(cnt$clock)
    );
    ray_triangle_intersection__fpu__div__rem rem(
        .d(rem$d),
        .q(rem$q),
        .clock(rem$clock)
    );
    ray_triangle_intersection__fpu__div__dvs dvs(
        .d(dvs$d),
        .q(dvs$q),
        .clock(dvs$clock)
    );
    ray_triangle_intersection__fpu__div__quo quo(
        .d(quo$d),
        .q(quo$q),
        .clock(quo$clock)
    );
    ray_triangle_intersection__fpu__div__sign sign(
        .d(sign$d),
        .q(sign$q),
        .clock(sign$clock)
    );
    ray_triangle_intersection__fpu__div__exp exp(
        .d(exp$d),
        .q(exp$q),
        .clock(exp$clock)
    );
    ray_triangle_intersection__fpu__div__sp sp(
        .d(sp$d),
        .q(sp$q),
        .clock(sp$clock)
    );
    ray_triangle_intersection__fpu__div__sp_bits sp_bits(
        .d(sp_bits$d),
        .q(sp_bits$q),
        .clock(sp_bits$clock)
    );
    ray_triangle_intersection__fpu__div__sp_flags sp_flags(
        .d(sp_flags$d),
        .q(sp_flags$q),
        .clock(sp_flags$clock)
    );
    
    // Update code
    always @(*) begin
        busy$clock = clk;
        cnt$clock = clk;
        rem$clock = clk;
        dvs$clock = clk;
        quo$clock = clk;
        sign$clock = clk;
        exp$clock = clk;
        sp$clock = clk;
        sp_bits$clock = clk;
        sp_flags$clock = clk;
        busy$d = busy$q;
        cnt$d = cnt$q;
        rem$d = rem$q;
        dvs$d = dvs$q;
        quo$d = quo$q;
        sign$d = sign$q;
        exp$d = exp$q;
        sp$d = sp$q;
        sp_bits$d = sp_bits$q;
        sp_flags$d = sp_flags$q;
        r_in = rem$q;
        d_in = dvs$q;
        q_in = quo$q;
        if (start_i) begin
            r_in = ((a_sig_i) & 26'h3ffffff);
            d_in = ((b_sig_i) & 26'h3ffffff);
            q_in = 32'h0;
        end
        q1 = ~(r_in < d_in);
        r1 = r_in << 32'h1;
        if (q1) begin
            r1 = (r_in - d_in) << 32'h1;
        end
        q2 = ~(r1 < d_in);
        r2 = r1 << 32'h1;
        if (q2) begin
            r2 = (r1 - d_in) << 32'h1;
        end
        q_next = q_in << 32'h2;
        if (q1) begin
            q_next = q_next | 32'h2;
        end
        if (q2) begin
            q_next = q_next | 32'h1;
        end
        rem$d = r2;
        quo$d = q_next;
        dvs$d = d_in;
        done_o = busy$q & (cnt$q == 32'hd) & ~start_i;
        if (start_i) begin
            busy$d = 1'b1;
            cnt$d = 32'h1;
            sign$d = sign_i;
            exp$d = exp_i;
            sp$d = sp_i;
            sp_bits$d = sp_bits_i;
            sp_flags$d = sp_flags_i;
        end
        else if (busy$q) begin
            cnt$d = cnt$q + 32'h1;
            if (cnt$q == 32'hd) begin
                busy$d = 1'b0;
            end
        end
        if (rst) begin
            busy$d = 1'b0;
            cnt$d = 32'h0;
        end
        busy_o = busy$q;
        sign_o = sign$q;
        exp_o = exp$q;
        sp_o = sp$q;
        sp_bits_o = sp_bits$q;
        sp_flags_o = sp_flags$q;
        sig_o = q_next;
        if (|r2) begin
            sig_o = q_next | 32'h1;
        end
    end
    
endmodule // ray_triangle_intersection__fpu__div


module ray_triangle_intersection__fpu__div__busy(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__busy


module ray_triangle_intersection__fpu__div__cnt(d,q,clock);
    
    // Module arguments
    input wire  [3:0] d;
    output reg  [3:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 4'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__cnt


module ray_triangle_intersection__fpu__div__dvs(d,q,clock);
    
    // Module arguments
    input wire  [25:0] d;
    output reg  [25:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 26'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__dvs


module ray_triangle_intersection__fpu__div__exp(d,q,clock);
    
    // Module arguments
    input wire  [9:0] d;
    output reg  [9:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 10'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__exp


module ray_triangle_intersection__fpu__div__quo(d,q,clock);
    
    // Module arguments
    input wire  [27:0] d;
    output reg  [27:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 28'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__quo


module ray_triangle_intersection__fpu__div__rem(d,q,clock);
    
    // Module arguments
    input wire  [25:0] d;
    output reg  [25:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 26'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__rem


module ray_triangle_intersection__fpu__div__sign(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__sign


module ray_triangle_intersection__fpu__div__sp(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__sp


module ray_triangle_intersection__fpu__div__sp_bits(d,q,clock);
    
    // Module arguments
    input wire  [31:0] d;
    output reg  [31:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 32'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__sp_bits


module ray_triangle_intersection__fpu__div__sp_flags(d,q,clock);
    
    // Module arguments
    input wire  [4:0] d;
    output reg  [4:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 5'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__div__sp_flags


module ray_triangle_intersection__fpu__flags(d,q,clock);
    
    // Module arguments
    input wire  [4:0] d;
    output reg  [4:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 5'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__flags


module ray_triangle_intersection__fpu__mul(a_sign_i,a_exp_i,a_sig_i,b_sign_i,b_exp_i,b_sig_i,sign_o,exp_o,sig_o);
    
    // Module arguments
    input wire  a_sign_i;
    input wire  [9:0] a_exp_i;
    input wire  [23:0] a_sig_i;
    input wire  b_sign_i;
    input wire  [9:0] b_exp_i;
    input wire  [23:0] b_sig_i;
    output reg  sign_o;
    output reg  [9:0] exp_o;
    output reg  [27:0] sig_o;
    
    // Local signals
    reg  [15:0] ah;
    reg  [15:0] al;
    reg  [15:0] bh;
    reg  [15:0] bl;
    reg  [31:0] ll;
    reg  [31:0] lh;
    reg  [31:0] hl;
    reg  [31:0] hh;
    reg  [31:0] upper;
    
    // Update code
    always @(*) begin
        sign_o = a_sign_i ^ b_sign_i;
        exp_o = a_exp_i + b_exp_i - 32'h7f;
        ah = ((a_sig_i[(32'h10)+:(8)]) & 16'hffff);
        al = a_sig_i[(32'h0)+:(16)];
        bh = ((b_sig_i[(32'h10)+:(8)]) & 16'hffff);
        bl = b_sig_i[(32'h0)+:(16)];
        ll = al * bl;
        lh = al * bh;
        hl = ah * bl;
        hh = ah * bh;
        upper = (hh << 32'h10) + hl + lh + (ll >> 32'h10);
        sig_o = upper[(32'h4)+:(28)];
        if (|upper[(32'h0)+:(4)] | |ll[(32'h0)+:(16)]) begin
            sig_o = upper[(32'h4)+:(28)] | 32'h1;
        end
    end
    
endmodule // ray_triangle_intersection__fpu__mul


module ray_triangle_intersection__fpu__ready(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__ready


module ray_triangle_intersection__fpu__result(d,q,clock);
    
    // Module arguments
    input wire  [31:0] d;
    output reg  [31:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 32'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__result


module ray_triangle_intersection__fpu__round(sign_i,exp_i,sig_i,sp_i,sp_bits_i,sp_flags_i,result_o,flags_o);
    
    // Module arguments
    input wire  sign_i;
    input wire  [9:0] exp_i;
    input wire  [27:0] sig_i;
    input wire  sp_i;
    input wire  [31:0] sp_bits_i;
    input wire  [4:0] sp_flags_i;
    output reg  [31:0] result_o;
    output reg  [4:0] flags_o;
    
    // Stub signals
    reg  [31:0] norm$x_i;
    wire  [31:0] norm$y_o;
    wire  [4:0] norm$lz_o;
    wire  norm$zero_o;
    
    // Local signals
    reg  [31:0] y;
    reg  [9:0] e;
    reg  e_le0;
    reg  e_ge255;
    reg  [9:0] exp_p1;
    reg  [9:0] neg_exp;
    reg  [9:0] ds_raw;
    reg  [9:0] ds;
    reg  [4:0] sh;
    reg  [31:0] mask;
    reg  [31:0] yd;
    reg  guard;
    reg  sticky;
    reg  [31:0] ebase;
    reg  [31:0] inc;
    reg  [31:0] pack;
    reg  nx;
    reg  tiny;
    reg  of;
    reg  [31:0] sign_word;
    
    // Sub module instances
    ray_triangle_intersection__fpu__round__norm norm(
        .x_i(norm$x_i),
        .y_o(norm$y_o),
        .lz_o(norm$lz_o),
        .zero_o(norm$zero_o)
    );
    
    // Update code
    always @(*) begin
        norm$x_i = ((sig_i) & 32'hffffffff) << 32'h4;
        y = norm$y_o;
        exp_p1 = exp_i + 32'h1;
        neg_exp = 32'h0 - exp_i;
        e = exp_p1 - ((norm$lz_o) & 10'h3ff);
        ds_raw = neg_exp + ((norm$lz_o) & 10'h3ff);
        e_le0 = e[32'h9] | ~|e;
        e_ge255 = ~e[32'h9] & (e >= 32'hff);
        ds = 32'h0;
        if (e_le0) begin
            ds = ds_raw;
        end
        sh = ds[(32'h0)+:(5)];
        if (|ds[(32'h5)+:(5)]) begin
            sh = 32'h1f;
        end
        mask = ~(((64'hffffffff) & 32'hffffffff) << sh);
        yd = y >> sh;
        guard = yd[32'h7];
        sticky = |yd[(32'h0)+:(7)] | |(y & mask);
        nx = guard | sticky;
        inc = 32'h0;
        if (guard & (sticky | yd[32'h8])) begin
            inc = 32'h1;
        end
        ebase = 32'h0;
        if (~e_le0) begin
            ebase = ((e[(32'h0)+:(8)]) & 32'hffffffff) << 32'h17;
        end
        pack = ebase | ((yd[(32'h8)+:(23)]) & 32'hffffffff);
        pack = pack + inc;
        of = e_ge255 | &pack[(32'h17)+:(8)];
        tiny = e_le0 & ~(~|e & &y[(32'h8)+:(24)] & y[32'h7]);
        sign_word = 32'h0;
        if (sign_i) begin
            sign_word = 64'h80000000;
        end
        if (sp_i) begin
            result_o = sp_bits_i;
            flags_o = sp_flags_i;
        end
        else if (norm$zero_o) begin
            result_o = sign_word;
            flags_o = 32'h0;
        end
        else if (of) begin
            result_o = sign_word | 32'h7f800000;
            flags_o = 32'h5;
        end
        else begin
            result_o = sign_word | pack;
            flags_o = 32'h0;
            if (nx) begin
                flags_o = 32'h1;
                if (tiny) begin
                    flags_o = 32'h3;
                end
            end
        end
    end
    
endmodule // ray_triangle_intersection__fpu__round


module ray_triangle_intersection__fpu__round__norm(x_i,y_o,lz_o,zero_o);
    
    // Module arguments
    input wire  [31:0] x_i;
    output reg  [31:0] y_o;
    output reg  [4:0] lz_o;
    output reg  zero_o;
    
    // Local signals
    reg  [31:0] t16;
    reg  [31:0] t8;
    reg  [31:0] t4;
    reg  [31:0] t2;
    reg  [31:0] t1;
    reg  z16;
    reg  z8;
    reg  z4;
    reg  z2;
    reg  z1;
    
    // Update code
    always @(*) begin
        zero_o = ~|x_i;
        z16 = ~|x_i[(32'h10)+:(16)];
        t16 = x_i;
        if (z16) begin
            t16 = x_i << 32'h10;
        end
        z8 = ~|t16[(32'h18)+:(8)];
        t8 = t16;
        if (z8) begin
            t8 = t16 << 32'h8;
        end
        z4 = ~|t8[(32'h1c)+:(4)];
        t4 = t8;
        if (z4) begin
            t4 = t8 << 32'h4;
        end
        z2 = ~|t4[(32'h1e)+:(2)];
        t2 = t4;
        if (z2) begin
            t2 = t4 << 32'h2;
        end
        z1 = ~t2[32'h1f];
        t1 = t2;
        if (z1) begin
            t1 = t2 << 32'h1;
        end
        y_o = t1;
        lz_o = 32'h0;
        if (z16) begin
            lz_o = lz_o | 32'h10;
        end
        if (z8) begin
            lz_o = lz_o | 32'h8;
        end
        if (z4) begin
            lz_o = lz_o | 32'h4;
        end
        if (z2) begin
            lz_o = lz_o | 32'h2;
        end
        if (z1) begin
            lz_o = lz_o | 32'h1;
        end
    end
    
endmodule // ray_triangle_intersection__fpu__round__norm


module ray_triangle_intersection__fpu__s1_a_exp(d,q,clock);
    
    // Module arguments
    input wire  [9:0] d;
    output reg  [9:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 10'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_a_exp


module ray_triangle_intersection__fpu__s1_a_sig(d,q,clock);
    
    // Module arguments
    input wire  [23:0] d;
    output reg  [23:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 24'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_a_sig


module ray_triangle_intersection__fpu__s1_a_sign(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_a_sign


module ray_triangle_intersection__fpu__s1_b_exp(d,q,clock);
    
    // Module arguments
    input wire  [9:0] d;
    output reg  [9:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 10'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_b_exp


module ray_triangle_intersection__fpu__s1_b_sig(d,q,clock);
    
    // Module arguments
    input wire  [23:0] d;
    output reg  [23:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 24'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_b_sig


module ray_triangle_intersection__fpu__s1_b_sign(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_b_sign


module ray_triangle_intersection__fpu__s1_op(d,q,clock);
    
    // Module arguments
    input wire  [1:0] d;
    output reg  [1:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 2'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_op


module ray_triangle_intersection__fpu__s1_sp(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_sp


module ray_triangle_intersection__fpu__s1_sp_bits(d,q,clock);
    
    // Module arguments
    input wire  [31:0] d;
    output reg  [31:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 32'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_sp_bits


module ray_triangle_intersection__fpu__s1_sp_flags(d,q,clock);
    
    // Module arguments
    input wire  [4:0] d;
    output reg  [4:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 5'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_sp_flags


module ray_triangle_intersection__fpu__s1_valid(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s1_valid


module ray_triangle_intersection__fpu__s2_exp(d,q,clock);
    
    // Module arguments
    input wire  [9:0] d;
    output reg  [9:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 10'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_exp


module ray_triangle_intersection__fpu__s2_sig(d,q,clock);
    
    // Module arguments
    input wire  [27:0] d;
    output reg  [27:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 28'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_sig


module ray_triangle_intersection__fpu__s2_sign(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_sign


module ray_triangle_intersection__fpu__s2_sp(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_sp


module ray_triangle_intersection__fpu__s2_sp_bits(d,q,clock);
    
    // Module arguments
    input wire  [31:0] d;
    output reg  [31:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 32'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_sp_bits


module ray_triangle_intersection__fpu__s2_sp_flags(d,q,clock);
    
    // Module arguments
    input wire  [4:0] d;
    output reg  [4:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 5'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_sp_flags


module ray_triangle_intersection__fpu__s2_valid(d,q,clock);
    
    // Module arguments
    input wire  d;
    output reg  q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 1'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__fpu__s2_valid


module ray_triangle_intersection__fpu__special(op_i,a_i,b_i,a_zero_i,a_inf_i,a_nan_i,a_snan_i,b_zero_i,b_inf_i,b_nan_i,b_snan_i,sp_o,bits_o,flags_o);
    
    // Module arguments
    input wire  [2:0] op_i;
    input wire  [31:0] a_i;
    input wire  [31:0] b_i;
    input wire  a_zero_i;
    input wire  a_inf_i;
    input wire  a_nan_i;
    input wire  a_snan_i;
    input wire  b_zero_i;
    input wire  b_inf_i;
    input wire  b_nan_i;
    input wire  b_snan_i;
    output reg  sp_o;
    output reg  [31:0] bits_o;
    output reg  [4:0] flags_o;
    
    // Local signals
    reg  sa;
    reg  sb;
    reg  [31:0] sx;
    
    // Update code
    always @(*) begin
        sa = a_i[32'h1f];
        sb = b_i[32'h1f];
        sx = 32'h0;
        if (sa ^ sb) begin
            sx = 64'h80000000;
        end
        sp_o = 1'b0;
        bits_o = 32'h0;
        flags_o = 32'h0;
        if (a_nan_i | b_nan_i) begin
            sp_o = 1'b1;
            bits_o = 32'h7fc00000;
            if (a_snan_i | b_snan_i) begin
                flags_o = 32'h10;
            end
        end
        else if (op_i < 32'h2) begin
            if (a_inf_i & b_inf_i & (sa ^ sb)) begin
                sp_o = 1'b1;
                bits_o = 32'h7fc00000;
                flags_o = 32'h10;
            end
            else if (a_inf_i) begin
                sp_o = 1'b1;
                bits_o = a_i;
            end
            else if (b_inf_i) begin
                sp_o = 1'b1;
                bits_o = b_i;
            end
            else if (a_zero_i & b_zero_i) begin
                sp_o = 1'b1;
                bits_o = a_i & b_i;
            end
            else if (a_zero_i) begin
                sp_o = 1'b1;
                bits_o = b_i;
            end
            else if (b_zero_i) begin
                sp_o = 1'b1;
                bits_o = a_i;
            end
        end
        else if (op_i == 32'h2) begin
            if ((a_inf_i & b_zero_i) | (a_zero_i & b_inf_i)) begin
                sp_o = 1'b1;
                bits_o = 32'h7fc00000;
                flags_o = 32'h10;
            end
            else if (a_inf_i | b_inf_i) begin
                sp_o = 1'b1;
                bits_o = sx | 32'h7f800000;
            end
            else if (a_zero_i | b_zero_i) begin
                sp_o = 1'b1;
                bits_o = sx;
            end
        end
        else begin
            if ((a_inf_i & b_inf_i) | (a_zero_i & b_zero_i)) begin
                sp_o = 1'b1;
                bits_o = 32'h7fc00000;
                flags_o = 32'h10;
            end
            else if (a_inf_i) begin
                sp_o = 1'b1;
                bits_o = sx | 32'h7f800000;
            end
            else if (b_inf_i) begin
                sp_o = 1'b1;
                bits_o = sx;
            end
            else if (b_zero_i) begin
                sp_o = 1'b1;
                bits_o = sx | 32'h7f800000;
                flags_o = 32'h8;
            end
            else if (a_zero_i) begin
                sp_o = 1'b1;
                bits_o = sx;
            end
        end
    end
    
endmodule // ray_triangle_intersection__fpu__special


module ray_triangle_intersection__fpu__ua(x_i,sign_o,exp_o,sig_o,zero_o,inf_o,nan_o,snan_o);
    
    // Module arguments
    input wire  [31:0] x_i;
    output reg  sign_o;
    output reg  [9:0] exp_o;
    output reg  [23:0] sig_o;
    output reg  zero_o;
    output reg  inf_o;
    output reg  nan_o;
    output reg  snan_o;
    
    // Stub signals
    reg  [31:0] norm$x_i;
    wire  [31:0] norm$y_o;
    wire  [4:0] norm$lz_o;
    wire  norm$zero_o;
    
    // Local signals
    reg  [7:0] efield;
    reg  [22:0] frac;
    reg  [23:0] raw;
    reg  [9:0] e10;
    reg  emax;
    
    // Sub module instances
    ray_triangle_intersection__fpu__ua__norm norm(
        .x_i(norm$x_i),
        .y_o(norm$y_o),
        .lz_o(norm$lz_o),
        .zero_o(norm$zero_o)
    );
    
    // Update code
    always @(*) begin
        efield = x_i[(32'h17)+:(8)];
        frac = x_i[(32'h0)+:(23)];
        sign_o = x_i[32'h1f];
        emax = &efield;
        raw = ((frac) & 24'hffffff);
        e10 = 32'h1;
        if (|efield) begin
            raw = ((frac) & 24'hffffff) | 32'h800000;
            e10 = ((efield) & 10'h3ff);
        end
        norm$x_i = ((raw) & 32'hffffffff) << 32'h8;
        sig_o = norm$y_o[(32'h8)+:(24)];
        exp_o = e10 - ((norm$lz_o) & 10'h3ff);
        zero_o = ~|efield & ~|frac;
        inf_o = emax & ~|frac;
        nan_o = emax & |frac;
        snan_o = emax & |frac & ~frac[32'h16];
    end
    
endmodule // ray_triangle_intersection__fpu__ua


module ray_triangle_intersection__fpu__ua__norm(x_i,y_o,lz_o,zero_o);
    
    // Module arguments
    input wire  [31:0] x_i;
    output reg  [31:0] y_o;
    output reg  [4:0] lz_o;
    output reg  zero_o;
    
    // Local signals
    reg  [31:0] t16;
    reg  [31:0] t8;
    reg  [31:0] t4;
    reg  [31:0] t2;
    reg  [31:0] t1;
    reg  z16;
    reg  z8;
    reg  z4;
    reg  z2;
    reg  z1;
    
    // Update code
    always @(*) begin
        zero_o = ~|x_i;
        z16 = ~|x_i[(32'h10)+:(16)];
        t16 = x_i;
        if (z16) begin
            t16 = x_i << 32'h10;
        end
        z8 = ~|t16[(32'h18)+:(8)];
        t8 = t16;
        if (z8) begin
            t8 = t16 << 32'h8;
        end
        z4 = ~|t8[(32'h1c)+:(4)];
        t4 = t8;
        if (z4) begin
            t4 = t8 << 32'h4;
        end
        z2 = ~|t4[(32'h1e)+:(2)];
        t2 = t4;
        if (z2) begin
            t2 = t4 << 32'h2;
        end
        z1 = ~t2[32'h1f];
        t1 = t2;
        if (z1) begin
            t1 = t2 << 32'h1;
        end
        y_o = t1;
        lz_o = 32'h0;
        if (z16) begin
            lz_o = lz_o | 32'h10;
        end
        if (z8) begin
            lz_o = lz_o | 32'h8;
        end
        if (z4) begin
            lz_o = lz_o | 32'h4;
        end
        if (z2) begin
            lz_o = lz_o | 32'h2;
        end
        if (z1) begin
            lz_o = lz_o | 32'h1;
        end
    end
    
endmodule // ray_triangle_intersection__fpu__ua__norm


module ray_triangle_intersection__fpu__ub(x_i,sign_o,exp_o,sig_o,zero_o,inf_o,nan_o,snan_o);
    
    // Module arguments
    input wire  [31:0] x_i;
    output reg  sign_o;
    output reg  [9:0] exp_o;
    output reg  [23:0] sig_o;
    output reg  zero_o;
    output reg  inf_o;
    output reg  nan_o;
    output reg  snan_o;
    
    // Stub signals
    reg  [31:0] norm$x_i;
    wire  [31:0] norm$y_o;
    wire  [4:0] norm$lz_o;
    wire  norm$zero_o;
    
    // Local signals
    reg  [7:0] efield;
    reg  [22:0] frac;
    reg  [23:0] raw;
    reg  [9:0] e10;
    reg  emax;
    
    // Sub module instances
    ray_triangle_intersection__fpu__ub__norm norm(
        .x_i(norm$x_i),
        .y_o(norm$y_o),
        .lz_o(norm$lz_o),
        .zero_o(norm$zero_o)
    );
    
    // Update code
    always @(*) begin
        efield = x_i[(32'h17)+:(8)];
        frac = x_i[(32'h0)+:(23)];
        sign_o = x_i[32'h1f];
        emax = &efield;
        raw = ((frac) & 24'hffffff);
        e10 = 32'h1;
        if (|efield) begin
            raw = ((frac) & 24'hffffff) | 32'h800000;
            e10 = ((efield) & 10'h3ff);
        end
        norm$x_i = ((raw) & 32'hffffffff) << 32'h8;
        sig_o = norm$y_o[(32'h8)+:(24)];
        exp_o = e10 - ((norm$lz_o) & 10'h3ff);
        zero_o = ~|efield & ~|frac;
        inf_o = emax & ~|frac;
        nan_o = emax & |frac;
        snan_o = emax & |frac & ~frac[32'h16];
    end
    
endmodule // ray_triangle_intersection__fpu__ub


module ray_triangle_intersection__fpu__ub__norm(x_i,y_o,lz_o,zero_o);
    
    // Module arguments
    input wire  [31:0] x_i;
    output reg  [31:0] y_o;
    output reg  [4:0] lz_o;
    output reg  zero_o;
    
    // Local signals
    reg  [31:0] t16;
    reg  [31:0] t8;
    reg  [31:0] t4;
    reg  [31:0] t2;
    reg  [31:0] t1;
    reg  z16;
    reg  z8;
    reg  z4;
    reg  z2;
    reg  z1;
    
    // Update code
    always @(*) begin
        zero_o = ~|x_i;
        z16 = ~|x_i[(32'h10)+:(16)];
        t16 = x_i;
        if (z16) begin
            t16 = x_i << 32'h10;
        end
        z8 = ~|t16[(32'h18)+:(8)];
        t8 = t16;
        if (z8) begin
            t8 = t16 << 32'h8;
        end
        z4 = ~|t8[(32'h1c)+:(4)];
        t4 = t8;
        if (z4) begin
            t4 = t8 << 32'h4;
        end
        z2 = ~|t4[(32'h1e)+:(2)];
        t2 = t4;
        if (z2) begin
            t2 = t4 << 32'h2;
        end
        z1 = ~t2[32'h1f];
        t1 = t2;
        if (z1) begin
            t1 = t2 << 32'h1;
        end
        y_o = t1;
        lz_o = 32'h0;
        if (z16) begin
            lz_o = lz_o | 32'h10;
        end
        if (z8) begin
            lz_o = lz_o | 32'h8;
        end
        if (z4) begin
            lz_o = lz_o | 32'h4;
        end
        if (z2) begin
            lz_o = lz_o | 32'h2;
        end
        if (z1) begin
            lz_o = lz_o | 32'h1;
        end
    end
    
endmodule // ray_triangle_intersection__fpu__ub__norm


module ray_triangle_intersection__issue_rom(address,data);
    
    // Module arguments
    input wire  [6:0] address;
    output reg  [16:0] data;
    
    // Update code (custom)
    always @*
    case (address)
        7'b0: data = 17'b11000011000011;
      7'b1: data = 17'b100000011100011;
      7'b10: data = 17'b11100011010011;
      7'b11: data = 17'b10001100001010101;
      7'b100: data = 17'b10001100001000101;
      7'b101: data = 17'b10001100001010101;
      7'b110: data = 17'b111000000110101;
      7'b111: data = 17'b11000010010011;
      7'b1000: data = 17'b10001100010010011;
      7'b1001: data = 17'b110100000110101;
      7'b1010: data = 17'b11100010100011;
      7'b1011: data = 17'b10001100010100101;
      7'b1100: data = 17'b10001100011110011;
      7'b1101: data = 17'b110000001000101;
      7'b1110: data = 17'b100000010110011;
      7'b1111: data = 17'b10001100011110101;
      7'b10000: data = 17'b10001100010010011;
      7'b10001: data = 17'b100000000100011;
      7'b10010: data = 17'b10001100010110001;
      7'b10011: data = 17'b10001100000100101;
      7'b10100: data = 17'b100001000110101;
      7'b10101: data = 17'b11100000010011;
      7'b10110: data = 17'b10001100000010001;
      7'b10111: data = 17'b11000000000011;
      7'b11000: data = 17'b1000101000110101;
      7'b11001: data = 17'b10001101000010111;
      7'b11010: data = 17'b1000001000110101;
      7'b11011: data = 17'b10001010001101001;
      7'b11100: data = 17'b1000000010101;
      7'b11101: data = 17'b11001000110001;
      7'b11110: data = 17'b101000000010101;
      7'b11111: data = 17'b111100001110101;
      7'b100000: data = 17'b1000110001;
      7'b100001: data = 17'b101000010000101;
      7'b100010: data = 17'b111100010000101;
      7'b100011: data = 17'b1000001110101;
      7'b100100: data = 17'b1100011;
      7'b100101: data = 17'b10001100000010011;
      7'b100110: data = 17'b0;
      7'b100111: data = 17'b100000000011;
      7'b101000: data = 17'b10001100000110101;
      7'b101001: data = 17'b1001000110101;
      7'b101010: data = 17'b0;
      7'b101011: data = 17'b0;
      7'b101100: data = 17'b10000001000111001;
      7'b101101: data = 17'b10000100001111001;
      7'b101110: data = 17'b1100001000101;
      7'b101111: data = 17'b1010101;
      7'b110000: data = 17'b100011000101;
      7'b110001: data = 17'b10001100001100001;
      7'b110010: data = 17'b1100011100101;
      7'b110011: data = 17'b11010101;
      7'b110100: data = 17'b101000110001;
      7'b110101: data = 17'b10001100000000001;
      7'b110110: data = 17'b0;
      7'b110111: data = 17'b10001100000100101;
      7'b111000: data = 17'b1000110001;
      7'b111001: data = 17'b0;
      7'b111010: data = 17'b10001100001110001;
      7'b111011: data = 17'b10000000000001001;
      7'b111100: data = 17'b100101;
      7'b111101: data = 17'b10000101000111001;
      7'b111110: data = 17'b0;
      7'b111111: data = 17'b10001001000111001;
      7'b1000000: data = 17'b0;
      default: data = 17'b0;
    endcase
            
endmodule // ray_triangle_intersection__issue_rom


module ray_triangle_intersection__miss(d,q,clock);
    
    // Module arguments
    input wire  [3:0] d;
    output reg  [3:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 4'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__miss


module ray_triangle_intersection__pc(d,q,clock);
    
    // Module arguments
    input wire  [6:0] d;
    output reg  [6:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 7'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__pc


module ray_triangle_intersection__rf(clk,ra_i,rb_i,rd_a_o,rd_b_o,we_i,wa_i,wd_i);
    
    // Module arguments
    input wire  clk;
    input wire  [4:0] ra_i;
    input wire  [4:0] rb_i;
    output reg  [31:0] rd_a_o;
    output reg  [31:0] rd_b_o;
    input wire  we_i;
    input wire  [4:0] wa_i;
    input wire  [31:0] wd_i;
    
    // Update code (custom)
    reg [31:0] mem [0:17];
    
    always @(*) begin
       rd_a_o = (ra_i < 6'd18) ? mem[ra_i] : 32'd0;
       rd_b_o = (rb_i < 6'd18) ? mem[rb_i] : 32'd0;
    end
    
    always @(posedge clk) begin
       if (we_i && (wa_i < 6'd18)) begin
          mem[wa_i] <= wd_i;
       end
    end
endmodule // ray_triangle_intersection__rf


module ray_triangle_intersection__state(d,q,clock);
    
    // Module arguments
    input wire  [1:0] d;
    output reg  [1:0] q;
    input wire  clock;
    
    // Enums
    localparam State$Load = 0;
    localparam State$WaitStart = 1;
    localparam State$Run = 2;
    localparam State$Done = 3;
    
    // Update code (custom)
    initial begin
       q = 64'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__state


module ray_triangle_intersection__word(d,q,clock);
    
    // Module arguments
    input wire  [3:0] d;
    output reg  [3:0] q;
    input wire  clock;
    
    // Update code (custom)
    initial begin
       q = 4'h0;
    end
    
    always @(posedge clock) begin
       q <= d;
    end
          
endmodule // ray_triangle_intersection__word
