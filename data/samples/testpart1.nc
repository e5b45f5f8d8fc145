%
O1001 (TESTPART1 - 10 MM MILD STEEL - F2000 MM/MIN)
(A test part like the thesis's chapter 5 parts, in mm. Features:)
(  D44 hole at X35 Y42.5, cut CCW from a lead-in at its centre side;)
(  30 x 10 slot, centres X75..105 Y20, one arc in R form and one in I/J form;)
(  15 x 15 square hole X80..95 Y50..65: four inner 90 degree corners, in G61 exact stop;)
(  outer contour 130 x 85 with a 15 x 15 notch: outer 90 degree corners and one inner one.)
(Kerf compensation was applied by CAM; the path is the tool-centre path.)
N10 G21 G90 G17 G40 G94
N20 G64 (continuous path, no corner slowdown)
N30 G00 X47. Y42.5
N40 M03 S1500
N50 G04 X0.5 (pierce)
N60 G01 X57. F2000.
N70 G03 X57. Y42.5 I-22. J0. (D44 full circle)
N80 M05
N90 G00 X90. Y20.
N100 M03
N110 G04 X0.5
N120 G01 Y25.
N130 X75.
N140 G03 X75. Y15. R5.
N150 G01 X105.
N160 G03 X105. Y25. I0. J5.
N170 G01 X90.
N180 M05
N190 G00 X87.5 Y57.5
N200 G61 (exact stop for the square hole)
N210 M03
N220 G04 X0.5
N230 G01 Y65.
N240 X80.
N250 Y50.
N260 X95.
N270 Y65.
N280 X87.5
N290 M05
N300 G64
N310 G00 X50. Y90.
N320 M03
N330 G04 X0.5
N340 G01 Y85.
N350 X115.
N360 Y70. (inner corner of the notch)
N370 X130.
N380 Y0.
N390 X0.
N400 Y85.
N410 X50.
N420 X53. Y88. (lead-out)
N430 M05
N440 G00 X140. Y100.
N450 M30
%
