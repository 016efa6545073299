// Verilog models of the cells of synth/cells.lib (library raytri_nand2).
//
// Same names, pins and functions as the Liberty file, so a netlist mapped
// by `raytri synth` (DIR/<design>/<design>_cells.v) simulates under Icarus
// or Verilator with this file. Areas (NAND2 equivalents) are in cells.lib.
`default_nettype none

module INV (input wire A, output wire Y);
  assign Y = ~A;
endmodule

module BUF (input wire A, output wire Y);
  assign Y = A;
endmodule

module NAND2 (input wire A, input wire B, output wire Y);
  assign Y = ~(A & B);
endmodule

module NOR2 (input wire A, input wire B, output wire Y);
  assign Y = ~(A | B);
endmodule

module AOI21 (input wire A, input wire B, input wire C, output wire Y);
  assign Y = ~((A & B) | C);
endmodule

module OAI21 (input wire A, input wire B, input wire C, output wire Y);
  assign Y = ~((A | B) & C);
endmodule

module AOI22 (input wire A, input wire B, input wire C, input wire D, output wire Y);
  assign Y = ~((A & B) | (C & D));
endmodule

module OAI22 (input wire A, input wire B, input wire C, input wire D, output wire Y);
  assign Y = ~((A | B) & (C | D));
endmodule

module XOR2 (input wire A, input wire B, output wire Y);
  assign Y = A ^ B;
endmodule

module XNOR2 (input wire A, input wire B, output wire Y);
  assign Y = ~(A ^ B);
endmodule

module MUX2 (input wire A, input wire B, input wire S, output wire Y);
  assign Y = S ? B : A;
endmodule

module DFF (input wire C, input wire D, output reg Q);
  always @(posedge C) Q <= D;
endmodule

`default_nettype wire
