%
O2002 (TESTPART2 - INCH PROGRAM - 0.125 IN ALUMINIUM)
(Plate 4.000 x 3.000 in with 0.250 in corner radii, a 1.000 in hole and a keyhole.)
(Arcs: I/J incremental, G91.1; R form; one negative R arc of more than 180 degrees.)
N1 G20 G90 G91.1 G17 G94
N2 G64 P0.002 (continuous path, 0.002 in tolerance)
(--- 1.000 in hole at X1.0 Y1.5 ---)
N3 G0 X1.25 Y1.5
N4 M3 S2000
N5 G4 P0.4
N6 G1 X1.5 F80.
N7 G2 X1.5 Y1.5 I-0.5 J0.
N8 M5
(--- keyhole: R0.25 round end around X2.75 Y1.5, negative R: 313 degree arc; 0.2 in tail down to Y0.9 ---)
N9 G0 X2.75 Y1.1
N10 M3
N11 G4 P0.4
N12 G1 X2.85
N13 Y1.270871
N14 G3 X2.65 Y1.270871 R-0.25
N15 G1 Y0.9
N16 X2.85
N161 Y1.1
N162 M5
(--- outer contour with R0.25 corners, CW ---)
N17 G0 X-0.1 Y0.5
N18 M3
N19 G4 P0.4
N20 G1 X0. Y0.5
N21 Y2.75
N22 G2 X0.25 Y3. I0.25 J0.
N23 G1 X3.75
N24 G2 X4. Y2.75 R0.25
N25 G1 Y0.25
N26 G2 X3.75 Y0. I-0.25 J0.
N27 G1 X0.25
N28 G2 X0. Y0.25 R0.25
N29 G1 Y0.5
N30 M5
N31 G0 X-1. Y-1.
N32 M30
%
