; GRBL 1.1 laser-mode program (diode/CO2 laser): a 80 x 50 mm nameplate.
; The beam is switched by S alone (M4 dynamic power stays on): S0 = off, S800 = cut.
; Rounded rectangle (R5 corners, I/J arcs), two D6 mounting holes, a triangle mark.
G21 ; mm
G90
M4 S0
G0 X5 Y0
; --- outline, CCW ---
G1 X75 Y0 S800 F1200
G3 X80 Y5 I0 J5
G1 X80 Y45
G3 X75 Y50 I-5 J0
G1 X5 Y50
G3 X0 Y45 I0 J-5
G1 X0 Y5
G3 X5 Y0 I5 J0
G0 X13 Y10 S0
; --- D6 holes ---
g1 s800
g2 x13 y10 i-3 j0
g0 x70 y10 s0
g1 s800
g2 x70 y10 i-3 j0
G0 X40 Y15 S0
; --- triangle mark ---
G1 X55 Y15 S600 F900
G1 X47.5 Y28
G1 X40 Y15
S0
G0 X0 Y0
M5
M2
