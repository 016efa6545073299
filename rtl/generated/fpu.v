

module fpu(clk,rst,start_i,op_i,a_i,b_i,result_o,flags_o,ready_o);
    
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
    fpu__ua ua(
        .x_i(ua$x_i),
        .sign_o(ua$sign_o),
        .exp_o(ua$exp_o),
        .sig_o(ua$sig_o),
        .zero_o(ua$zero_o),
        .inf_o(ua$inf_o),
        .nan_o(ua$nan_o),
        .snan_o(ua$snan_o)
    );
    fpu__ub ub(
        .x_i(ub$x_i),
        .sign_o(ub$sign_o),
        .exp_o(ub$exp_o),
        .sig_o(ub$sig_o),
        .zero_o(ub$zero_o),
        .inf_o(ub$inf_o),
        .nan_o(ub$nan_o),
        .snan_o(ub$snan_o)
    );
    fpu__cmp cmp(
        .a_i(cmp$a_i),
        .b_i(cmp$b_i),
        .result_o(cmp$result_o),
        .nv_o(cmp$nv_o)
    );
    fpu__special special(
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
    fpu__add add(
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
    fpu__mul mul(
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
    fpu__div div(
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
    fpu__round round(
        .sign_i(round$sign_i),
        .exp_i(round$exp_i),
        .sig_i(round$sig_i),
        .sp_i(round$sp_i),
        .sp_bits_i(round$sp_bits_i),
        .sp_flags_i(round$sp_flags_i),
        .result_o(round$result_o),
        .flags_o(round$flags_o)
    );
    fpu__s1_valid s1_valid(
        .d(s1_valid$d),
        .q(s1_valid$q),
        .clock(s1_valid$clock)
    );
    fpu__s1_op s1_op(
        .d(s1_op$d),
        .q(s1_op$q),
        .clock(s1_op$clock)
    );
    fpu__s1_a_sign s1_a_sign(
        .d(s1_a_sign$d),
        .q(s1_a_sign$q),
        .clock(s1_a_sign$clock)
    );
    fpu__s1_a_exp s1_a_exp(
        .d(s1_a_exp$d),
        .q(s1_a_exp$q),
        .clock(s1_a_exp$clock)
    );
    fpu__s1_a_sig s1_a_sig(
        .d(s1_a_sig$d),
        .q(s1_a_sig$q),
        .clock(s1_a_sig$clock)
    );
    fpu__s1_b_sign s1_b_sign(
        .d(s1_b_sign$d),
        .q(s1_b_sign$q),
        .clock(s1_b_sign$clock)
    );
    fpu__s1_b_exp s1_b_exp(
        .d(s1_b_exp$d),
        .q(s1_b_exp$q),
        .clock(s1_b_exp$clock)
    );
    fpu__s1_b_sig s1_b_sig(
        .d(s1_b_sig$d),
        .q(s1_b_sig$q),
        .clock(s1_b_sig$clock)
    );
    fpu__s1_sp s1_sp(
        .d(s1_sp$d),
        .q(s1_sp$q),
        .clock(s1_sp$clock)
    );
    fpu__s1_sp_bits s1_sp_bits(
        .d(s1_sp_bits$d),
        .q(s1_sp_bits$q),
        .clock(s1_sp_bits$clock)
    );
    fpu__s1_sp_flags s1_sp_flags(
        .d(s1_sp_flags$d),
        .q(s1_sp_flags$q),
        .clock(s1_sp_flags$clock)
    );
    fpu__s2_valid s2_valid(
        .d(s2_valid$d),
        .q(s2_valid$q),
        .clock(s2_valid$clock)
    );
    fpu__s2_sign s2_sign(
        .d(s2_sign$d),
        .q(s2_sign$q),
        .clock(s2_sign$clock)
    );
    fpu__s2_exp s2_exp(
        .d(s2_exp$d),
        .q(s2_exp$q),
        .clock(s2_exp$clock)
    );
    fpu__s2_sig s2_sig(
        .d(s2_sig$d),
        .q(s2_sig$q),
        .clock(s2_sig$clock)
    );
    fpu__s2_sp s2_sp(
        .d(s2_sp$d),
        .q(s2_sp$q),
        .clock(s2_sp$clock)
    );
    fpu__s2_sp_bits s2_sp_bits(
        .d(s2_sp_bits$d),
        .q(s2_sp_bits$q),
        .clock(s2_sp_bits$clock)
    );
    fpu__s2_sp_flags s2_sp_flags(
        .d(s2_sp_flags$d),
        .q(s2_sp_flags$q),
        .clock(s2_sp_flags$clock)
    );
    fpu__result result(
        .d(result$d),
        .q(result$q),
        .clock(result$clock)
    );
    fpu__flags flags(
        .d(flags$d),
        .q(flags$q),
        .clock(flags$clock)
    );
    fpu__ready ready(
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
    
endmodule // fpu


module fpu__add(a_sign_i,a_exp_i,a_sig_i,b_sign_i,b_exp_i,b_sig_i,sign_o,exp_o,sig_o);
    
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
    
endmodule // fpu__add


module fpu__cmp(a_i,b_i,result_o,nv_o);
    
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
    
endmodule // fpu__cmp


module fpu__div(clk,rst,start_i,a_sig_i,b_sig_i,sign_i,exp_i,sp_i,sp_bits_i,sp_flags_i,busy_o,done_o,sign_o,exp_o,sig_o,sp_o,sp_bits_o,sp_flags_o);
    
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
    fpu__div__busy busy(
        .d(busy$d),
        .q(busy$q),
        .clock(busy$clock)
    );
    fpu__div__cnt cnt(
        .d(cnt$d),
        .q(cnt$q),
        .clock(cnt$clock)
    );
    fpu__div__rem rem(
        .d(rem$d),
        .q(rem$q),
        .clock(rem$clock)
    );
    fpu__div__dvs dvs(
        .d(dvs$d),
        .q(dvs$q),
        .clock(dvs$clock)
    );
    fpu__div__quo quo(
        .d(quo$d),
        .q(quo$q),
        .clock(quo$clock)
    );
    fpu__div__sign sign(
        .d(sign$d),
        .q(sign$q),
        .clock(sign$clock)
    );
    fpu__div__exp exp(
        .d(exp$d),
        .q(exp$q),
        .clock(exp$clock)
    );
    fpu__div__sp sp(
        .d(sp$d),
        .q(sp$q),
        .clock(sp$clock)
    );
    fpu__div__sp_bits sp_bits(
        .d(sp_bits$d),
        .q(sp_bits$q),
        .clock(sp_bits$clock)
    );
    fpu__div__sp_flags sp_flags(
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
    
endmodule // fpu__div


module fpu__div__busy(d,q,clock);
    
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
          
endmodule // fpu__div__busy


module fpu__div__cnt(d,q,clock);
    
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
          
endmodule // fpu__div__cnt


module fpu__div__dvs(d,q,clock);
    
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
          
endmodule // fpu__div__dvs


module fpu__div__exp(d,q,clock);
    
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
          
endmodule // fpu__div__exp


module fpu__div__quo(d,q,clock);
    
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
          
endmodule // fpu__div__quo


module fpu__div__rem(d,q,clock);
    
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
          
endmodule // fpu__div__rem


module fpu__div__sign(d,q,clock);
    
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
          
endmodule // fpu__div__sign


module fpu__div__sp(d,q,clock);
    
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
          
endmodule // fpu__div__sp


module fpu__div__sp_bits(d,q,clock);
    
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
          
endmodule // fpu__div__sp_bits


module fpu__div__sp_flags(d,q,clock);
    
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
          
endmodule // fpu__div__sp_flags


module fpu__flags(d,q,clock);
    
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
          
endmodule // fpu__flags


module fpu__mul(a_sign_i,a_exp_i,a_sig_i,b_sign_i,b_exp_i,b_sig_i,sign_o,exp_o,sig_o);
    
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
    
endmodule // fpu__mul


module fpu__ready(d,q,clock);
    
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
          
endmodule // fpu__ready


module fpu__result(d,q,clock);
    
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
          
endmodule // fpu__result


module fpu__round(sign_i,exp_i,sig_i,sp_i,sp_bits_i,sp_flags_i,result_o,flags_o);
    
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
    fpu__round__norm norm(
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
    
endmodule // fpu__round


module fpu__round__norm(x_i,y_o,lz_o,zero_o);
    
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
    
endmodule // fpu__round__norm


module fpu__s1_a_exp(d,q,clock);
    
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
          
endmodule // fpu__s1_a_exp


module fpu__s1_a_sig(d,q,clock);
    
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
          
endmodule // fpu__s1_a_sig


module fpu__s1_a_sign(d,q,clock);
    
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
          
endmodule // fpu__s1_a_sign


module fpu__s1_b_exp(d,q,clock);
    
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
          
endmodule // fpu__s1_b_exp


module fpu__s1_b_sig(d,q,clock);
    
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
          
endmodule // fpu__s1_b_sig


module fpu__s1_b_sign(d,q,clock);
    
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
          
endmodule // fpu__s1_b_sign


module fpu__s1_op(d,q,clock);
    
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
          
endmodule // fpu__s1_op


module fpu__s1_sp(d,q,clock);
    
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
          
endmodule // fpu__s1_sp


module fpu__s1_sp_bits(d,q,clock);
    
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
          
endmodule // fpu__s1_sp_bits


module fpu__s1_sp_flags(d,q,clock);
    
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
          
endmodule // fpu__s1_sp_flags


module fpu__s1_valid(d,q,clock);
    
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
          
endmodule // fpu__s1_valid


module fpu__s2_exp(d,q,clock);
    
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
          
endmodule // fpu__s2_exp


module fpu__s2_sig(d,q,clock);
    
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
          
endmodule // fpu__s2_sig


module fpu__s2_sign(d,q,clock);
    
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
          
endmodule // fpu__s2_sign


module fpu__s2_sp(d,q,clock);
    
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
          
endmodule // fpu__s2_sp


module fpu__s2_sp_bits(d,q,clock);
    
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
          
endmodule // fpu__s2_sp_bits


module fpu__s2_sp_flags(d,q,clock);
    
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
          
endmodule // fpu__s2_sp_flags


module fpu__s2_valid(d,q,clock);
    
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
          
endmodule // fpu__s2_valid


module fpu__special(op_i,a_i,b_i,a_zero_i,a_inf_i,a_nan_i,a_snan_i,b_zero_i,b_inf_i,b_nan_i,b_snan_i,sp_o,bits_o,flags_o);
    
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
    
endmodule // fpu__special


module fpu__ua(x_i,sign_o,exp_o,sig_o,zero_o,inf_o,nan_o,snan_o);
    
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
    fpu__ua__norm norm(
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
    
endmodule // fpu__ua


module fpu__ua__norm(x_i,y_o,lz_o,zero_o);
    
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
    
endmodule // fpu__ua__norm


module fpu__ub(x_i,sign_o,exp_o,sig_o,zero_o,inf_o,nan_o,snan_o);
    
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
    fpu__ub__norm norm(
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
    
endmodule // fpu__ub


module fpu__ub__norm(x_i,y_o,lz_o,zero_o);
    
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
    
endmodule // fpu__ub__norm
