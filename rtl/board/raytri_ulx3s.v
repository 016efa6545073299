// raytri_ulx3s - the ULX3S bitstream's top (rtl/board/boards.rs): the
// board's pins, the PLL and the board top. Wiring only, no logic.
//
//   clk_25mhz (G2)  the 25 MHz oscillator -> raytri_pll (an EHXPLLL whose
//                   parameters `ecppll` writes at build time) -> clk
//   ftdi_txd (M1)   the FT231X's TXD -> the board top's uart_rx
//   ftdi_rxd (L4)   the board top's uart_tx -> the FT231X's RXD
//   led[7:0]        the board top's leds[7:0] (B2 C2 C1 D2 D1 E2 E1 H3):
//                   [0] alive, [1] busy, [2] last result a hit, [3] error,
//                   [4] in reset, [7:5] off
//   wifi_gpio0 (L2) held high: the ESP32 then leaves the FPGA alone
//
// raytri_ulx3s_core is the Rust-HDL board top (rtl/board/board_top.rs),
// emitted with its link timing made for the PLL's clock; it holds itself in
// reset for its first cycles and on a break, as on the HX8K. A simulation of
// the board runs raytri_ulx3s_core at the PLL's clock.
module raytri_ulx3s(
    input  wire       clk_25mhz,
    input  wire       ftdi_txd,
    output wire       ftdi_rxd,
    output wire [7:0] led,
    output wire       wifi_gpio0
);
    wire clk;
    wire locked;
    raytri_pll pll(.clkin(clk_25mhz), .clkout(clk), .locked(locked));
    raytri_ulx3s_core core(.clk(clk), .uart_rx(ftdi_txd), .uart_tx(ftdi_rxd), .leds(led));
    assign wifi_gpio0 = 1'b1;
endmodule
