;Generated from temp.svg 3c47ad132c924e4163598e56cb2f44d2ca1eb7ab
; gc_nexgen gc_options: beamOS:0.12.1a2.post30.dev0+g075cbf2a on 20a6a61ccbaf, gc_nextgen:0.1, enabled:true, precision:0.05, optimize_travel:true, small_paths_first:true, clip_working_area:true, clipRect:0,0,500,390, userAgent:Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/100.0.4896.75 Safari/537.36
; created:2023-01-12 16:37:12
; laser params: {u'#000000': {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}, u'#010202': {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}, u'#e52424': {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#e52424', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}}

; speedup cooling fan
M3S0
G4P0.5
M5
; end speedup cooling fan

; gcode_before_job - color: #010202
M100P100 ; mrbeam_compressor: 100
G4P0.2

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnku,node:path,mb:color:#010202,mb:id:pathSlctbcdvnku,mb:clone_of:line491_5_,clip_working_area_clipped:false
G0X314.86Y252.54
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X315.48Y250.80
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnku,node:path,mb:color:#010202,mb:id:pathSlctbcdvnku,mb:clone_of:line491_5_,clip_working_area_clipped:false
G0X314.86Y252.54
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X315.48Y250.80
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkv,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkv,mb:clone_of:line493_5_,clip_working_area_clipped:false
G0X315.94Y252.92
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X316.55Y251.18
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkv,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkv,mb:clone_of:line493_5_,clip_working_area_clipped:false
G0X315.94Y252.92
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X316.55Y251.18
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkx,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkx,mb:clone_of:line497_5_,clip_working_area_clipped:false
G0X318.09Y253.69
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X318.71Y251.94
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkx,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkx,mb:clone_of:line497_5_,clip_working_area_clipped:false
G0X318.09Y253.69
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X318.71Y251.94
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnky,node:path,mb:color:#010202,mb:id:pathSlctbcdvnky,mb:clone_of:line499_5_,clip_working_area_clipped:false
G0X319.17Y254.07
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X319.79Y252.32
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnky,node:path,mb:color:#010202,mb:id:pathSlctbcdvnky,mb:clone_of:line499_5_,clip_working_area_clipped:false
G0X319.17Y254.07
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X319.79Y252.32
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkz,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkz,mb:clone_of:line501_5_,clip_working_area_clipped:false
G0X320.25Y254.45
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X320.87Y252.71
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkz,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkz,mb:clone_of:line501_5_,clip_working_area_clipped:false
G0X320.25Y254.45
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X320.87Y252.71
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkk,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkk,mb:clone_of:line471_6_,clip_working_area_clipped:false
G0X321.33Y254.83
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X321.95Y253.09
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkk,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkk,mb:clone_of:line471_6_,clip_working_area_clipped:false
G0X321.33Y254.83
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X321.95Y253.09
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkm,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkm,mb:clone_of:line475_6_,clip_working_area_clipped:false
G0X323.48Y255.60
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X324.10Y253.85
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkm,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkm,mb:clone_of:line475_6_,clip_working_area_clipped:false
G0X323.48Y255.60
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X324.10Y253.85
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkn,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkn,mb:clone_of:line477_6_,clip_working_area_clipped:false
G0X324.56Y255.98
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X325.18Y254.23
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkn,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkn,mb:clone_of:line477_6_,clip_working_area_clipped:false
G0X324.56Y255.98
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X325.18Y254.23
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnko,node:path,mb:color:#010202,mb:id:pathSlctbcdvnko,mb:clone_of:line479_6_,clip_working_area_clipped:false
G0X325.64Y256.36
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X326.26Y254.62
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnko,node:path,mb:color:#010202,mb:id:pathSlctbcdvnko,mb:clone_of:line479_6_,clip_working_area_clipped:false
G0X325.64Y256.36
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X326.26Y254.62
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkp,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkp,mb:clone_of:line481_6_,clip_working_area_clipped:false
G0X326.72Y256.74
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X327.34Y255.00
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkp,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkp,mb:clone_of:line481_6_,clip_working_area_clipped:false
G0X326.72Y256.74
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X327.34Y255.00
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkr,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkr,mb:clone_of:line485_6_,clip_working_area_clipped:false
G0X328.88Y257.51
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X329.49Y255.76
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkr,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkr,mb:clone_of:line485_6_,clip_working_area_clipped:false
G0X328.88Y257.51
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X329.49Y255.76
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnks,node:path,mb:color:#010202,mb:id:pathSlctbcdvnks,mb:clone_of:line487_6_,clip_working_area_clipped:false
G0X329.95Y257.89
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X330.57Y256.14
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnks,node:path,mb:color:#010202,mb:id:pathSlctbcdvnks,mb:clone_of:line487_6_,clip_working_area_clipped:false
G0X329.95Y257.89
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X330.57Y256.14
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkt,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkt,mb:clone_of:line489_6_,clip_working_area_clipped:false
G0X331.03Y258.27
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X331.65Y256.52
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkt,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkt,mb:clone_of:line489_6_,clip_working_area_clipped:false
G0X331.03Y258.27
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X331.65Y256.52
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnka,node:path,mb:color:#010202,mb:id:pathSlctbcdvnka,mb:clone_of:line451_6_,clip_working_area_clipped:false
G0X332.11Y258.65
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X332.73Y256.91
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnka,node:path,mb:color:#010202,mb:id:pathSlctbcdvnka,mb:clone_of:line451_6_,clip_working_area_clipped:false
G0X332.11Y258.65
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X332.73Y256.91
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkc,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkc,mb:clone_of:line455_6_,clip_working_area_clipped:false
G0X334.27Y259.41
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X334.88Y257.67
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkc,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkc,mb:clone_of:line455_6_,clip_working_area_clipped:false
G0X334.27Y259.41
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X334.88Y257.67
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkd,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkd,mb:clone_of:line457_6_,clip_working_area_clipped:false
G0X335.34Y259.80
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X335.96Y258.05
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkd,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkd,mb:clone_of:line457_6_,clip_working_area_clipped:false
G0X335.34Y259.80
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X335.96Y258.05
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnke,node:path,mb:color:#010202,mb:id:pathSlctbcdvnke,mb:clone_of:line459_6_,clip_working_area_clipped:false
G0X336.42Y260.18
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X337.04Y258.43
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnke,node:path,mb:color:#010202,mb:id:pathSlctbcdvnke,mb:clone_of:line459_6_,clip_working_area_clipped:false
G0X336.42Y260.18
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X337.04Y258.43
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkf,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkf,mb:clone_of:line461_6_,clip_working_area_clipped:false
G0X337.50Y260.56
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X338.12Y258.82
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkf,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkf,mb:clone_of:line461_6_,clip_working_area_clipped:false
G0X337.50Y260.56
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X338.12Y258.82
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkh,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkh,mb:clone_of:line465_6_,clip_working_area_clipped:false
G0X339.66Y261.32
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X340.28Y259.58
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkh,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkh,mb:clone_of:line465_6_,clip_working_area_clipped:false
G0X339.66Y261.32
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X340.28Y259.58
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnki,node:path,mb:color:#010202,mb:id:pathSlctbcdvnki,mb:clone_of:line467_6_,clip_working_area_clipped:false
G0X340.74Y261.71
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X341.35Y259.96
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnki,node:path,mb:color:#010202,mb:id:pathSlctbcdvnki,mb:clone_of:line467_6_,clip_working_area_clipped:false
G0X340.74Y261.71
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X341.35Y259.96
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkj,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkj,mb:clone_of:line469_6_,clip_working_area_clipped:false
G0X341.81Y262.09
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X342.43Y260.34
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkj,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkj,mb:clone_of:line469_6_,clip_working_area_clipped:false
G0X341.81Y262.09
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X342.43Y260.34
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnjz,node:path,mb:color:#010202,mb:id:pathSlctbcdvnjz,mb:clone_of:line429_6_,clip_working_area_clipped:false
G0X342.89Y262.47
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X343.51Y260.72
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnjz,node:path,mb:color:#010202,mb:id:pathSlctbcdvnjz,mb:clone_of:line429_6_,clip_working_area_clipped:false
G0X342.89Y262.47
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X343.51Y260.72
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk1,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk1,mb:clone_of:line433_6_,clip_working_area_clipped:false
G0X345.05Y263.23
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X345.67Y261.49
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk1,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk1,mb:clone_of:line433_6_,clip_working_area_clipped:false
G0X345.05Y263.23
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X345.67Y261.49
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk2,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk2,mb:clone_of:line435_6_,clip_working_area_clipped:false
G0X346.13Y263.61
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X346.75Y261.87
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk2,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk2,mb:clone_of:line435_6_,clip_working_area_clipped:false
G0X346.13Y263.61
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X346.75Y261.87
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk3,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk3,mb:clone_of:line437_6_,clip_working_area_clipped:false
G0X347.21Y264.00
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X347.82Y262.25
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk3,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk3,mb:clone_of:line437_6_,clip_working_area_clipped:false
G0X347.21Y264.00
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X347.82Y262.25
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk4,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk4,mb:clone_of:line439_6_,clip_working_area_clipped:false
G0X348.28Y264.38
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X348.90Y262.63
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk4,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk4,mb:clone_of:line439_6_,clip_working_area_clipped:false
G0X348.28Y264.38
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X348.90Y262.63
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk7,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk7,mb:clone_of:line445_6_,clip_working_area_clipped:false
G0X350.44Y265.14
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X351.06Y263.40
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk7,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk7,mb:clone_of:line445_6_,clip_working_area_clipped:false
G0X350.44Y265.14
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X351.06Y263.40
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk8,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk8,mb:clone_of:line447_6_,clip_working_area_clipped:false
G0X351.52Y265.52
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X352.14Y263.78
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk8,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk8,mb:clone_of:line447_6_,clip_working_area_clipped:false
G0X351.52Y265.52
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X352.14Y263.78
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk9,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk9,mb:clone_of:line449_6_,clip_working_area_clipped:false
G0X352.60Y265.91
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X353.22Y264.16
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk9,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk9,mb:clone_of:line449_6_,clip_working_area_clipped:false
G0X352.60Y265.91
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X353.22Y264.16
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk6,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk6,mb:clone_of:line443_6_,clip_working_area_clipped:false
G0X353.68Y266.29
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X354.29Y264.54
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk6,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk6,mb:clone_of:line443_6_,clip_working_area_clipped:false
G0X353.68Y266.29
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X354.29Y264.54
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk5,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk5,mb:clone_of:line441_6_,clip_working_area_clipped:false
G0X348.77Y266.44
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X349.98Y263.02
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk5,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk5,mb:clone_of:line441_6_,clip_working_area_clipped:false
G0X348.77Y266.44
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X349.98Y263.02
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnk0,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk0,mb:clone_of:line431_6_,clip_working_area_clipped:false
G0X343.38Y264.53
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X344.59Y261.11
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnk0,node:path,mb:color:#010202,mb:id:pathSlctbcdvnk0,mb:clone_of:line431_6_,clip_working_area_clipped:false
G0X343.38Y264.53
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X344.59Y261.11
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkg,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkg,mb:clone_of:line463_6_,clip_working_area_clipped:false
G0X337.99Y262.62
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X339.20Y259.20
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkg,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkg,mb:clone_of:line463_6_,clip_working_area_clipped:false
G0X337.99Y262.62
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X339.20Y259.20
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkb,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkb,mb:clone_of:line453_6_,clip_working_area_clipped:false
G0X332.59Y260.71
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X333.81Y257.29
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkb,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkb,mb:clone_of:line453_6_,clip_working_area_clipped:false
G0X332.59Y260.71
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X333.81Y257.29
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkq,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkq,mb:clone_of:line483_6_,clip_working_area_clipped:false
G0X327.20Y258.80
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X328.42Y255.38
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkq,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkq,mb:clone_of:line483_6_,clip_working_area_clipped:false
G0X327.20Y258.80
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X328.42Y255.38
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkl,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkl,mb:clone_of:line473_6_,clip_working_area_clipped:false
G0X321.81Y256.89
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X323.02Y253.47
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkl,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkl,mb:clone_of:line473_6_,clip_working_area_clipped:false
G0X321.81Y256.89
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X323.02Y253.47
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#010202, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#010202', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnkw,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkw,mb:clone_of:line495_5_,clip_working_area_clipped:false
G0X316.42Y254.98
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X317.63Y251.56
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnkw,node:path,mb:color:#010202,mb:id:pathSlctbcdvnkw,mb:clone_of:line495_5_,clip_working_area_clipped:false
G0X316.42Y254.98
F200;#010202
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #010202

G1X317.63Y251.56
M05

; gcode_before_job - color: #e52424
M100P100 ; mrbeam_compressor: 100
G4P0.2

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#e52424, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#e52424', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnh6,node:path,mb:color:#e52424,mb:id:pathSlctbcdvnh6,mb:clone_of:path619_6_,clip_working_area_clipped:false
G0X344.98Y270.74
F200;#e52424
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #e52424

G1X345.82Y270.88
G1X346.60Y270.73
G1X347.33Y270.27
G1X347.75Y269.62
G1X347.87Y268.85
G1X347.68Y268.11
G1X347.19Y267.43
G1X346.49Y266.97
G1X319.92Y257.56
G1X319.14Y257.47
G1X318.37Y257.66
G1X317.73Y258.09
G1X317.35Y258.64
G1X317.19Y259.41
G1X317.37Y260.24
G1X317.87Y260.92
G1X318.56Y261.38
G1X344.98Y270.74
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnh6,node:path,mb:color:#e52424,mb:id:pathSlctbcdvnh6,mb:clone_of:path619_6_,clip_working_area_clipped:false
G0X344.98Y270.74
F200;#e52424
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #e52424

G1X345.82Y270.88
G1X346.60Y270.73
G1X347.33Y270.27
G1X347.75Y269.62
G1X347.87Y268.85
G1X347.68Y268.11
G1X347.19Y267.43
G1X346.49Y266.97
G1X319.92Y257.56
G1X319.14Y257.47
G1X318.37Y257.66
G1X317.73Y258.09
G1X317.35Y258.64
G1X317.19Y259.41
G1X317.37Y260.24
G1X317.87Y260.92
G1X318.56Y261.38
G1X344.98Y270.74
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#e52424, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#e52424', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnh9,node:path,mb:color:#e52424,mb:id:pathSlctbcdvnh9,mb:clone_of:path674_6_,clip_working_area_clipped:false
G0X351.44Y252.52
F200;#e52424
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #e52424

G1X352.17Y252.94
G1X352.69Y253.55
G1X352.96Y254.37
G1X352.88Y255.13
G1X352.49Y255.81
G1X351.88Y256.27
G1X351.07Y256.49
G1X350.24Y256.40
G1X323.66Y246.99
G1X323.00Y246.57
G1X322.51Y245.94
G1X322.29Y245.21
G1X322.34Y244.53
G1X322.70Y243.84
G1X323.37Y243.31
G1X324.18Y243.09
G1X325.01Y243.17
G1X351.44Y252.52
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnh9,node:path,mb:color:#e52424,mb:id:pathSlctbcdvnh9,mb:clone_of:path674_6_,clip_working_area_clipped:false
G0X351.44Y252.52
F200;#e52424
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #e52424

G1X352.17Y252.94
G1X352.69Y253.55
G1X352.96Y254.37
G1X352.88Y255.13
G1X352.49Y255.81
G1X351.88Y256.27
G1X351.07Y256.49
G1X350.24Y256.40
G1X323.66Y246.99
G1X323.00Y246.57
G1X322.51Y245.94
G1X322.29Y245.21
G1X322.34Y244.53
G1X322.70Y243.84
G1X323.37Y243.31
G1X324.18Y243.09
G1X325.01Y243.17
G1X351.44Y252.52
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#e52424, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#e52424', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnig,node:path,mb:color:#e52424,mb:id:pathSlctbcdvnig,mb:clone_of:wa_jugado-0,clip_working_area_clipped:false
G0X323.44Y355.10
F200;#e52424
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #e52424

G1X318.09Y353.21
G1X317.72Y353.24
G1X317.49Y353.54
G1X317.56Y353.90
G1X317.79Y354.07
G1X323.13Y355.97
G1X317.78Y371.08
G1X312.00Y370.27
G1X307.04Y367.27
G1X318.17Y335.85
G1X309.93Y332.93
G1X309.85Y333.15
G1X314.33Y335.86
G1X309.37Y349.88
G1X303.98Y347.98
G1X303.64Y347.98
G1X303.28Y348.12
G1X303.06Y348.31
G1X302.89Y348.61
G1X302.83Y348.91
G1X302.90Y349.29
G1X303.11Y349.61
G1X303.34Y349.79
G1X308.72Y351.71
G1X303.75Y365.73
G1X297.97Y364.93
G1X293.01Y361.93
G1X303.59Y332.05
G1X308.78Y332.77
G1X308.85Y332.55
G1X287.84Y325.11
G1X341.21Y174.39
G1X371.54Y185.13
G1X382.66Y153.73
G1X388.40Y154.51
G1X393.41Y157.51
G1X388.05Y172.63
G1X382.71Y170.74
G1X382.33Y170.77
G1X382.11Y171.07
G1X382.17Y171.43
G1X382.40Y171.60
G1X387.75Y173.50
G1X323.44Y355.10
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnig,node:path,mb:color:#e52424,mb:id:pathSlctbcdvnig,mb:clone_of:wa_jugado-0,clip_working_area_clipped:false
G0X323.44Y355.10
F200;#e52424
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #e52424

G1X318.09Y353.21
G1X317.72Y353.24
G1X317.49Y353.54
G1X317.56Y353.90
G1X317.79Y354.07
G1X323.13Y355.97
G1X317.78Y371.08
G1X312.00Y370.27
G1X307.04Y367.27
G1X318.17Y335.85
G1X309.93Y332.93
G1X309.85Y333.15
G1X314.33Y335.86
G1X309.37Y349.88
G1X303.98Y347.98
G1X303.64Y347.98
G1X303.28Y348.12
G1X303.06Y348.31
G1X302.89Y348.61
G1X302.83Y348.91
G1X302.90Y349.29
G1X303.11Y349.61
G1X303.34Y349.79
G1X308.72Y351.71
G1X303.75Y365.73
G1X297.97Y364.93
G1X293.01Y361.93
G1X303.59Y332.05
G1X308.78Y332.77
G1X308.85Y332.55
G1X287.84Y325.11
G1X341.21Y174.39
G1X371.54Y185.13
G1X382.66Y153.73
G1X388.40Y154.51
G1X393.41Y157.51
G1X388.05Y172.63
G1X382.71Y170.74
G1X382.33Y170.77
G1X382.11Y171.07
G1X382.17Y171.43
G1X382.40Y171.60
G1X387.75Y173.50
G1X323.44Y355.10
M05

; gcode_before_job - color: #000000
M100P100 ; mrbeam_compressor: 100
G4P0.2

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnel,node:path,mb:color:#000000,mb:id:pathSlctbcdvnel,mb:clone_of:wa_qotaju-0,clip_working_area_clipped:false
G0X330.28Y326.08
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.26Y325.66
G1X329.15Y325.52
G1X329.16Y325.28
G1X329.30Y325.09
G1X329.52Y325.04
G1X330.50Y325.37
G1X330.61Y325.16
G1X329.59Y324.74
G1X329.47Y324.60
G1X329.48Y324.36
G1X329.62Y324.18
G1X329.80Y324.12
G1X330.82Y324.46
G1X330.93Y324.24
G1X329.51Y323.71
G1X329.40Y323.92
G1X329.56Y324.01
G1X329.34Y324.14
G1X329.19Y324.46
G1X329.29Y324.86
G1X328.94Y325.15
G1X328.87Y325.59
G1X329.16Y325.93
G1X330.17Y326.29
G1X330.28Y326.08
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnel,node:path,mb:color:#000000,mb:id:pathSlctbcdvnel,mb:clone_of:wa_qotaju-0,clip_working_area_clipped:false
G0X330.28Y326.08
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.26Y325.66
G1X329.15Y325.52
G1X329.16Y325.28
G1X329.30Y325.09
G1X329.52Y325.04
G1X330.50Y325.37
G1X330.61Y325.16
G1X329.59Y324.74
G1X329.47Y324.60
G1X329.48Y324.36
G1X329.62Y324.18
G1X329.80Y324.12
G1X330.82Y324.46
G1X330.93Y324.24
G1X329.51Y323.71
G1X329.40Y323.92
G1X329.56Y324.01
G1X329.34Y324.14
G1X329.19Y324.46
G1X329.29Y324.86
G1X328.94Y325.15
G1X328.87Y325.59
G1X329.16Y325.93
G1X330.17Y326.29
G1X330.28Y326.08
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnek,node:path,mb:color:#000000,mb:id:pathSlctbcdvnek,mb:clone_of:wa_buzywu-0,clip_working_area_clipped:false
G0X331.19Y323.50
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.17Y323.09
G1X330.06Y322.94
G1X330.07Y322.70
G1X330.21Y322.52
G1X330.43Y322.47
G1X331.41Y322.80
G1X331.52Y322.59
G1X330.50Y322.17
G1X330.38Y322.03
G1X330.39Y321.79
G1X330.53Y321.60
G1X330.71Y321.55
G1X331.73Y321.89
G1X331.84Y321.67
G1X330.43Y321.14
G1X330.32Y321.35
G1X330.47Y321.44
G1X330.26Y321.57
G1X330.10Y321.89
G1X330.20Y322.29
G1X329.85Y322.58
G1X329.78Y323.02
G1X330.07Y323.35
G1X331.08Y323.72
G1X331.19Y323.50
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnek,node:path,mb:color:#000000,mb:id:pathSlctbcdvnek,mb:clone_of:wa_buzywu-0,clip_working_area_clipped:false
G0X331.19Y323.50
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.17Y323.09
G1X330.06Y322.94
G1X330.07Y322.70
G1X330.21Y322.52
G1X330.43Y322.47
G1X331.41Y322.80
G1X331.52Y322.59
G1X330.50Y322.17
G1X330.38Y322.03
G1X330.39Y321.79
G1X330.53Y321.60
G1X330.71Y321.55
G1X331.73Y321.89
G1X331.84Y321.67
G1X330.43Y321.14
G1X330.32Y321.35
G1X330.47Y321.44
G1X330.26Y321.57
G1X330.10Y321.89
G1X330.20Y322.29
G1X329.85Y322.58
G1X329.78Y323.02
G1X330.07Y323.35
G1X331.08Y323.72
G1X331.19Y323.50
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnep,node:path,mb:color:#000000,mb:id:pathSlctbcdvnep,mb:clone_of:wa_vaxuxo-0,clip_working_area_clipped:false
G0X333.13Y322.16
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.68Y331.86
G1X329.52Y331.92
G1X328.69Y331.69
G1X328.06Y331.80
G1X327.57Y332.18
G1X327.01Y333.11
G1X324.95Y332.43
G1X324.82Y332.22
G1X328.90Y320.67
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnep,node:path,mb:color:#000000,mb:id:pathSlctbcdvnep,mb:clone_of:wa_vaxuxo-0,clip_working_area_clipped:false
G0X333.13Y322.16
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.68Y331.86
G1X329.52Y331.92
G1X328.69Y331.69
G1X328.06Y331.80
G1X327.57Y332.18
G1X327.01Y333.11
G1X324.95Y332.43
G1X324.82Y332.22
G1X328.90Y320.67
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnej,node:path,mb:color:#000000,mb:id:pathSlctbcdvnej,mb:clone_of:wa_tifavy-0,clip_working_area_clipped:false
G0X331.27Y319.84
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.15Y319.60
G1X330.96Y319.46
G1X330.72Y319.40
G1X330.45Y319.45
G1X330.15Y319.77
G1X330.09Y320.04
G1X330.13Y320.28
G1X330.29Y320.50
G1X330.54Y320.63
G1X330.99Y320.55
G1X331.18Y320.84
G1X331.43Y321.00
G1X331.72Y321.04
G1X331.97Y320.96
G1X332.17Y320.77
G1X332.30Y320.48
G1X332.31Y320.24
G1X332.22Y319.98
G1X332.02Y319.79
G1X331.78Y319.70
G1X331.54Y319.70
G1X331.27Y319.84
M05
G0X332.03Y320.50
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.84Y320.72
G1X331.51Y320.74
G1X331.29Y320.56
G1X331.27Y320.23
G1X331.45Y320.00
G1X331.78Y319.98
G1X332.01Y320.16
G1X332.03Y320.50
M05
G0X330.58Y320.35
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.38Y320.18
G1X330.39Y319.86
G1X330.59Y319.69
G1X330.86Y319.71
G1X331.03Y319.91
G1X331.01Y320.19
G1X330.80Y320.36
G1X330.58Y320.35
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnej,node:path,mb:color:#000000,mb:id:pathSlctbcdvnej,mb:clone_of:wa_tifavy-0,clip_working_area_clipped:false
G0X331.27Y319.84
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.15Y319.60
G1X330.96Y319.46
G1X330.72Y319.40
G1X330.45Y319.45
G1X330.15Y319.77
G1X330.09Y320.04
G1X330.13Y320.28
G1X330.29Y320.50
G1X330.54Y320.63
G1X330.99Y320.55
G1X331.18Y320.84
G1X331.43Y321.00
G1X331.72Y321.04
G1X331.97Y320.96
G1X332.17Y320.77
G1X332.30Y320.48
G1X332.31Y320.24
G1X332.22Y319.98
G1X332.02Y319.79
G1X331.78Y319.70
G1X331.54Y319.70
G1X331.27Y319.84
M05
G0X332.03Y320.50
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.84Y320.72
G1X331.51Y320.74
G1X331.29Y320.56
G1X331.27Y320.23
G1X331.45Y320.00
G1X331.78Y319.98
G1X332.01Y320.16
G1X332.03Y320.50
M05
G0X330.58Y320.35
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.38Y320.18
G1X330.39Y319.86
G1X330.59Y319.69
G1X330.86Y319.71
G1X331.03Y319.91
G1X331.01Y320.19
G1X330.80Y320.36
G1X330.58Y320.35
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnei,node:path,mb:color:#000000,mb:id:pathSlctbcdvnei,mb:clone_of:wa_botejo-0,clip_working_area_clipped:false
G0X332.59Y318.17
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.48Y318.34
G1X332.64Y318.63
G1X332.62Y318.84
G1X332.48Y319.03
G1X332.31Y319.09
G1X332.07Y319.05
G1X331.92Y318.92
G1X331.85Y318.75
G1X331.91Y318.46
G1X331.71Y318.36
G1X331.46Y318.68
G1X331.22Y318.70
G1X331.01Y318.59
G1X330.94Y318.43
G1X330.96Y318.24
G1X331.08Y318.07
G1X331.33Y318.00
G1X331.39Y317.77
G1X331.31Y317.73
G1X331.05Y317.78
G1X330.86Y317.92
G1X330.72Y318.16
G1X330.68Y318.47
G1X330.77Y318.73
G1X330.98Y318.91
G1X331.27Y318.98
G1X331.61Y318.85
G1X331.86Y319.25
G1X332.32Y319.37
G1X332.66Y319.22
G1X332.88Y318.82
G1X332.84Y318.39
G1X332.59Y318.17
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnei,node:path,mb:color:#000000,mb:id:pathSlctbcdvnei,mb:clone_of:wa_botejo-0,clip_working_area_clipped:false
G0X332.59Y318.17
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.48Y318.34
G1X332.64Y318.63
G1X332.62Y318.84
G1X332.48Y319.03
G1X332.31Y319.09
G1X332.07Y319.05
G1X331.92Y318.92
G1X331.85Y318.75
G1X331.91Y318.46
G1X331.71Y318.36
G1X331.46Y318.68
G1X331.22Y318.70
G1X331.01Y318.59
G1X330.94Y318.43
G1X330.96Y318.24
G1X331.08Y318.07
G1X331.33Y318.00
G1X331.39Y317.77
G1X331.31Y317.73
G1X331.05Y317.78
G1X330.86Y317.92
G1X330.72Y318.16
G1X330.68Y318.47
G1X330.77Y318.73
G1X330.98Y318.91
G1X331.27Y318.98
G1X331.61Y318.85
G1X331.86Y319.25
G1X332.32Y319.37
G1X332.66Y319.22
G1X332.88Y318.82
G1X332.84Y318.39
G1X332.59Y318.17
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvneh,node:path,mb:color:#000000,mb:id:pathSlctbcdvneh,mb:clone_of:wa_zofihe-0,clip_working_area_clipped:false
G0X332.75Y316.83
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.57Y316.76
G1X332.24Y317.59
G1X332.44Y317.70
G1X332.75Y316.83
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvneh,node:path,mb:color:#000000,mb:id:pathSlctbcdvneh,mb:clone_of:wa_zofihe-0,clip_working_area_clipped:false
G0X332.75Y316.83
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.57Y316.76
G1X332.24Y317.59
G1X332.44Y317.70
G1X332.75Y316.83
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvneg,node:path,mb:color:#000000,mb:id:pathSlctbcdvneg,mb:clone_of:wa_teruqo-0,clip_working_area_clipped:false
G0X332.99Y315.14
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.36Y314.95
G1X331.94Y315.05
G1X331.68Y315.47
G1X331.76Y315.93
G1X332.06Y316.16
G1X332.99Y316.50
G1X333.35Y316.55
G1X333.61Y316.45
G1X333.86Y316.07
G1X333.84Y315.64
G1X333.60Y315.39
G1X332.99Y315.14
M05
G0X333.61Y316.04
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.47Y316.23
G1X333.29Y316.28
G1X332.65Y316.09
G1X332.00Y315.81
G1X331.92Y315.64
G1X331.95Y315.45
G1X332.09Y315.26
G1X332.26Y315.21
G1X332.90Y315.40
G1X333.55Y315.69
G1X333.63Y315.85
G1X333.61Y316.04
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvneg,node:path,mb:color:#000000,mb:id:pathSlctbcdvneg,mb:clone_of:wa_teruqo-0,clip_working_area_clipped:false
G0X332.99Y315.14
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.36Y314.95
G1X331.94Y315.05
G1X331.68Y315.47
G1X331.76Y315.93
G1X332.06Y316.16
G1X332.99Y316.50
G1X333.35Y316.55
G1X333.61Y316.45
G1X333.86Y316.07
G1X333.84Y315.64
G1X333.60Y315.39
G1X332.99Y315.14
M05
G0X333.61Y316.04
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.47Y316.23
G1X333.29Y316.28
G1X332.65Y316.09
G1X332.00Y315.81
G1X331.92Y315.64
G1X331.95Y315.45
G1X332.09Y315.26
G1X332.26Y315.21
G1X332.90Y315.40
G1X333.55Y315.69
G1X333.63Y315.85
G1X333.61Y316.04
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnef,node:path,mb:color:#000000,mb:id:pathSlctbcdvnef,mb:clone_of:wa_haxufy-0,clip_working_area_clipped:false
G0X334.41Y313.81
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.10Y314.24
G1X332.74Y314.24
G1X332.53Y314.05
G1X332.53Y313.80
G1X332.72Y313.59
G1X332.95Y313.57
G1X333.02Y313.35
G1X332.77Y313.30
G1X332.51Y313.41
G1X332.37Y313.56
G1X332.25Y314.03
G1X332.41Y314.35
G1X332.83Y314.54
G1X334.24Y314.12
G1X333.96Y314.93
G1X334.16Y315.04
G1X334.59Y313.91
G1X334.41Y313.81
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnef,node:path,mb:color:#000000,mb:id:pathSlctbcdvnef,mb:clone_of:wa_haxufy-0,clip_working_area_clipped:false
G0X334.41Y313.81
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.10Y314.24
G1X332.74Y314.24
G1X332.53Y314.05
G1X332.53Y313.80
G1X332.72Y313.59
G1X332.95Y313.57
G1X333.02Y313.35
G1X332.77Y313.30
G1X332.51Y313.41
G1X332.37Y313.56
G1X332.25Y314.03
G1X332.41Y314.35
G1X332.83Y314.54
G1X334.24Y314.12
G1X333.96Y314.93
G1X334.16Y315.04
G1X334.59Y313.91
G1X334.41Y313.81
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndo,node:path,mb:color:#000000,mb:id:pathSlctbcdvndo,mb:clone_of:path690_6_,clip_working_area_clipped:false
G0X336.82Y311.75
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X340.07Y302.53
G1X339.98Y302.38
G1X339.19Y302.04
G1X338.77Y301.56
G1X338.63Y300.96
G1X338.81Y299.96
G1X338.71Y299.82
G1X336.66Y299.10
G1X336.51Y299.19
G1X332.58Y310.34
G1X332.67Y310.48
G1X336.56Y311.87
G1X336.74Y311.85
G1X336.82Y311.75
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndo,node:path,mb:color:#000000,mb:id:pathSlctbcdvndo,mb:clone_of:path690_6_,clip_working_area_clipped:false
G0X336.82Y311.75
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X340.07Y302.53
G1X339.98Y302.38
G1X339.19Y302.04
G1X338.77Y301.56
G1X338.63Y300.96
G1X338.81Y299.96
G1X338.71Y299.82
G1X336.66Y299.10
G1X336.51Y299.19
G1X332.58Y310.34
G1X332.67Y310.48
G1X336.56Y311.87
G1X336.74Y311.85
G1X336.82Y311.75
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndp,node:path,mb:color:#000000,mb:id:pathSlctbcdvndp,mb:clone_of:path694_6_,clip_working_area_clipped:false
G0X325.49Y307.73
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X328.73Y298.52
G1X328.64Y298.37
G1X327.85Y298.03
G1X327.43Y297.55
G1X327.29Y296.95
G1X327.47Y295.95
G1X327.38Y295.80
G1X325.32Y295.09
G1X325.18Y295.18
G1X321.25Y306.32
G1X321.34Y306.47
G1X325.23Y307.85
G1X325.40Y307.84
G1X325.49Y307.73
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndp,node:path,mb:color:#000000,mb:id:pathSlctbcdvndp,mb:clone_of:path694_6_,clip_working_area_clipped:false
G0X325.49Y307.73
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X328.73Y298.52
G1X328.64Y298.37
G1X327.85Y298.03
G1X327.43Y297.55
G1X327.29Y296.95
G1X327.47Y295.95
G1X327.38Y295.80
G1X325.32Y295.09
G1X325.18Y295.18
G1X321.25Y306.32
G1X321.34Y306.47
G1X325.23Y307.85
G1X325.40Y307.84
G1X325.49Y307.73
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne7,node:path,mb:color:#000000,mb:id:pathSlctbcdvne7,mb:clone_of:wa_zapopa-0,clip_working_area_clipped:false
G0X321.45Y309.79
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.82Y309.52
G1X321.53Y309.41
G1X321.15Y309.67
G1X321.05Y309.90
G1X323.08Y310.65
G1X323.19Y310.44
G1X321.45Y309.79
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne7,node:path,mb:color:#000000,mb:id:pathSlctbcdvne7,mb:clone_of:wa_zapopa-0,clip_working_area_clipped:false
G0X321.45Y309.79
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.82Y309.52
G1X321.53Y309.41
G1X321.15Y309.67
G1X321.05Y309.90
G1X323.08Y310.65
G1X323.19Y310.44
G1X321.45Y309.79
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne8,node:path,mb:color:#000000,mb:id:pathSlctbcdvne8,mb:clone_of:wa_tazubo-0,clip_working_area_clipped:false
G0X322.60Y311.49
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.29Y311.91
G1X320.93Y311.92
G1X320.72Y311.72
G1X320.72Y311.48
G1X320.91Y311.26
G1X321.14Y311.25
G1X321.21Y311.02
G1X320.96Y310.97
G1X320.70Y311.08
G1X320.56Y311.24
G1X320.44Y311.70
G1X320.60Y312.03
G1X321.02Y312.22
G1X322.43Y311.80
G1X322.15Y312.61
G1X322.35Y312.71
G1X322.78Y311.59
G1X322.60Y311.49
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne8,node:path,mb:color:#000000,mb:id:pathSlctbcdvne8,mb:clone_of:wa_tazubo-0,clip_working_area_clipped:false
G0X322.60Y311.49
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.29Y311.91
G1X320.93Y311.92
G1X320.72Y311.72
G1X320.72Y311.48
G1X320.91Y311.26
G1X321.14Y311.25
G1X321.21Y311.02
G1X320.96Y310.97
G1X320.70Y311.08
G1X320.56Y311.24
G1X320.44Y311.70
G1X320.60Y312.03
G1X321.02Y312.22
G1X322.43Y311.80
G1X322.15Y312.61
G1X322.35Y312.71
G1X322.78Y311.59
G1X322.60Y311.49
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne9,node:path,mb:color:#000000,mb:id:pathSlctbcdvne9,mb:clone_of:wa_havofu-0,clip_working_area_clipped:false
G0X321.52Y312.85
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.34Y312.79
G1X321.02Y313.62
G1X321.21Y313.72
G1X321.52Y312.85
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne9,node:path,mb:color:#000000,mb:id:pathSlctbcdvne9,mb:clone_of:wa_havofu-0,clip_working_area_clipped:false
G0X321.52Y312.85
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.34Y312.79
G1X321.02Y313.62
G1X321.21Y313.72
G1X321.52Y312.85
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnea,node:path,mb:color:#000000,mb:id:pathSlctbcdvnea,mb:clone_of:wa_cyvaja-0,clip_working_area_clipped:false
G0X321.36Y314.19
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.25Y314.36
G1X321.41Y314.65
G1X321.39Y314.87
G1X321.25Y315.06
G1X321.09Y315.12
G1X320.85Y315.07
G1X320.69Y314.95
G1X320.62Y314.78
G1X320.68Y314.49
G1X320.49Y314.38
G1X320.23Y314.71
G1X320.00Y314.73
G1X319.79Y314.61
G1X319.71Y314.46
G1X319.73Y314.26
G1X319.85Y314.09
G1X320.10Y314.02
G1X320.16Y313.80
G1X320.09Y313.75
G1X319.83Y313.80
G1X319.63Y313.95
G1X319.49Y314.19
G1X319.45Y314.50
G1X319.54Y314.75
G1X319.75Y314.93
G1X320.05Y315.00
G1X320.38Y314.87
G1X320.64Y315.27
G1X321.10Y315.39
G1X321.44Y315.24
G1X321.66Y314.84
G1X321.61Y314.41
G1X321.36Y314.19
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnea,node:path,mb:color:#000000,mb:id:pathSlctbcdvnea,mb:clone_of:wa_cyvaja-0,clip_working_area_clipped:false
G0X321.36Y314.19
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.25Y314.36
G1X321.41Y314.65
G1X321.39Y314.87
G1X321.25Y315.06
G1X321.09Y315.12
G1X320.85Y315.07
G1X320.69Y314.95
G1X320.62Y314.78
G1X320.68Y314.49
G1X320.49Y314.38
G1X320.23Y314.71
G1X320.00Y314.73
G1X319.79Y314.61
G1X319.71Y314.46
G1X319.73Y314.26
G1X319.85Y314.09
G1X320.10Y314.02
G1X320.16Y313.80
G1X320.09Y313.75
G1X319.83Y313.80
G1X319.63Y313.95
G1X319.49Y314.19
G1X319.45Y314.50
G1X319.54Y314.75
G1X319.75Y314.93
G1X320.05Y315.00
G1X320.38Y314.87
G1X320.64Y315.27
G1X321.10Y315.39
G1X321.44Y315.24
G1X321.66Y314.84
G1X321.61Y314.41
G1X321.36Y314.19
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvneb,node:path,mb:color:#000000,mb:id:pathSlctbcdvneb,mb:clone_of:wa_wozuri-0,clip_working_area_clipped:false
G0X320.19Y315.62
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X319.56Y315.43
G1X319.13Y315.53
G1X318.88Y315.95
G1X318.96Y316.41
G1X319.25Y316.64
G1X320.18Y316.98
G1X320.55Y317.03
G1X320.81Y316.93
G1X321.06Y316.55
G1X321.03Y316.12
G1X320.80Y315.87
G1X320.19Y315.62
M05
G0X320.80Y316.52
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X320.66Y316.71
G1X320.48Y316.76
G1X319.85Y316.57
G1X319.20Y316.29
G1X319.12Y316.12
G1X319.14Y315.93
G1X319.28Y315.74
G1X319.46Y315.69
G1X320.10Y315.88
G1X320.74Y316.17
G1X320.82Y316.33
G1X320.80Y316.52
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvneb,node:path,mb:color:#000000,mb:id:pathSlctbcdvneb,mb:clone_of:wa_wozuri-0,clip_working_area_clipped:false
G0X320.19Y315.62
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X319.56Y315.43
G1X319.13Y315.53
G1X318.88Y315.95
G1X318.96Y316.41
G1X319.25Y316.64
G1X320.18Y316.98
G1X320.55Y317.03
G1X320.81Y316.93
G1X321.06Y316.55
G1X321.03Y316.12
G1X320.80Y315.87
G1X320.19Y315.62
M05
G0X320.80Y316.52
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X320.66Y316.71
G1X320.48Y316.76
G1X319.85Y316.57
G1X319.20Y316.29
G1X319.12Y316.12
G1X319.14Y315.93
G1X319.28Y315.74
G1X319.46Y315.69
G1X320.10Y315.88
G1X320.74Y316.17
G1X320.82Y316.33
G1X320.80Y316.52
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvneo,node:path,mb:color:#000000,mb:id:pathSlctbcdvneo,mb:clone_of:wa_foryso-0,clip_working_area_clipped:false
G0X321.80Y318.15
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.34Y327.85
G1X318.18Y327.91
G1X317.35Y327.68
G1X316.72Y327.79
G1X316.24Y328.17
G1X315.67Y329.10
G1X313.62Y328.42
G1X313.48Y328.21
G1X317.57Y316.65
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvneo,node:path,mb:color:#000000,mb:id:pathSlctbcdvneo,mb:clone_of:wa_foryso-0,clip_working_area_clipped:false
G0X321.80Y318.15
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.34Y327.85
G1X318.18Y327.91
G1X317.35Y327.68
G1X316.72Y327.79
G1X316.24Y328.17
G1X315.67Y329.10
G1X313.62Y328.42
G1X313.48Y328.21
G1X317.57Y316.65
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnec,node:path,mb:color:#000000,mb:id:pathSlctbcdvnec,mb:clone_of:wa_bijily-0,clip_working_area_clipped:false
G0X319.97Y319.53
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.95Y319.11
G1X318.83Y318.97
G1X318.84Y318.73
G1X318.98Y318.55
G1X319.21Y318.50
G1X320.18Y318.83
G1X320.29Y318.61
G1X319.27Y318.20
G1X319.16Y318.05
G1X319.16Y317.81
G1X319.31Y317.63
G1X319.48Y317.58
G1X320.50Y317.91
G1X320.61Y317.70
G1X319.20Y317.16
G1X319.09Y317.38
G1X319.24Y317.47
G1X319.03Y317.59
G1X318.87Y317.91
G1X318.98Y318.31
G1X318.63Y318.60
G1X318.55Y319.04
G1X318.85Y319.38
G1X319.86Y319.74
G1X319.97Y319.53
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnec,node:path,mb:color:#000000,mb:id:pathSlctbcdvnec,mb:clone_of:wa_bijily-0,clip_working_area_clipped:false
G0X319.97Y319.53
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.95Y319.11
G1X318.83Y318.97
G1X318.84Y318.73
G1X318.98Y318.55
G1X319.21Y318.50
G1X320.18Y318.83
G1X320.29Y318.61
G1X319.27Y318.20
G1X319.16Y318.05
G1X319.16Y317.81
G1X319.31Y317.63
G1X319.48Y317.58
G1X320.50Y317.91
G1X320.61Y317.70
G1X319.20Y317.16
G1X319.09Y317.38
G1X319.24Y317.47
G1X319.03Y317.59
G1X318.87Y317.91
G1X318.98Y318.31
G1X318.63Y318.60
G1X318.55Y319.04
G1X318.85Y319.38
G1X319.86Y319.74
G1X319.97Y319.53
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvned,node:path,mb:color:#000000,mb:id:pathSlctbcdvned,mb:clone_of:wa_nyxome-0,clip_working_area_clipped:false
G0X319.06Y322.10
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.04Y321.68
G1X317.92Y321.54
G1X317.93Y321.30
G1X318.07Y321.12
G1X318.30Y321.07
G1X319.27Y321.40
G1X319.38Y321.19
G1X318.36Y320.77
G1X318.25Y320.63
G1X318.25Y320.39
G1X318.40Y320.20
G1X318.57Y320.15
G1X319.59Y320.48
G1X319.70Y320.27
G1X318.29Y319.73
G1X318.18Y319.95
G1X318.33Y320.04
G1X318.12Y320.16
G1X317.96Y320.48
G1X318.07Y320.88
G1X317.71Y321.18
G1X317.64Y321.62
G1X317.93Y321.95
G1X318.95Y322.31
G1X319.06Y322.10
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvned,node:path,mb:color:#000000,mb:id:pathSlctbcdvned,mb:clone_of:wa_nyxome-0,clip_working_area_clipped:false
G0X319.06Y322.10
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.04Y321.68
G1X317.92Y321.54
G1X317.93Y321.30
G1X318.07Y321.12
G1X318.30Y321.07
G1X319.27Y321.40
G1X319.38Y321.19
G1X318.36Y320.77
G1X318.25Y320.63
G1X318.25Y320.39
G1X318.40Y320.20
G1X318.57Y320.15
G1X319.59Y320.48
G1X319.70Y320.27
G1X318.29Y319.73
G1X318.18Y319.95
G1X318.33Y320.04
G1X318.12Y320.16
G1X317.96Y320.48
G1X318.07Y320.88
G1X317.71Y321.18
G1X317.64Y321.62
G1X317.93Y321.95
G1X318.95Y322.31
G1X319.06Y322.10
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnen,node:path,mb:color:#000000,mb:id:pathSlctbcdvnen,mb:clone_of:wa_siviwu-0,clip_working_area_clipped:false
G0X310.68Y314.21
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X307.23Y323.92
G1X307.07Y323.97
G1X306.24Y323.74
G1X305.61Y323.85
G1X305.12Y324.23
G1X304.56Y325.16
G1X302.50Y324.48
G1X302.37Y324.27
G1X306.45Y312.72
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnen,node:path,mb:color:#000000,mb:id:pathSlctbcdvnen,mb:clone_of:wa_siviwu-0,clip_working_area_clipped:false
G0X310.68Y314.21
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X307.23Y323.92
G1X307.07Y323.97
G1X306.24Y323.74
G1X305.61Y323.85
G1X305.12Y324.23
G1X304.56Y325.16
G1X302.50Y324.48
G1X302.37Y324.27
G1X306.45Y312.72
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne3,node:path,mb:color:#000000,mb:id:pathSlctbcdvne3,mb:clone_of:wa_carohu-0,clip_working_area_clipped:false
G0X309.71Y311.91
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X309.54Y311.85
G1X307.82Y312.01
G1X307.71Y312.24
G1X309.40Y312.12
G1X309.21Y312.67
G1X308.64Y312.49
G1X308.53Y312.71
G1X309.10Y312.94
G1X309.04Y313.15
G1X309.23Y313.26
G1X309.34Y313.05
G1X309.68Y313.15
G1X309.79Y312.93
G1X309.46Y312.78
G1X309.71Y311.91
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne3,node:path,mb:color:#000000,mb:id:pathSlctbcdvne3,mb:clone_of:wa_carohu-0,clip_working_area_clipped:false
G0X309.71Y311.91
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X309.54Y311.85
G1X307.82Y312.01
G1X307.71Y312.24
G1X309.40Y312.12
G1X309.21Y312.67
G1X308.64Y312.49
G1X308.53Y312.71
G1X309.10Y312.94
G1X309.04Y313.15
G1X309.23Y313.26
G1X309.34Y313.05
G1X309.68Y313.15
G1X309.79Y312.93
G1X309.46Y312.78
G1X309.71Y311.91
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne2,node:path,mb:color:#000000,mb:id:pathSlctbcdvne2,mb:clone_of:wa_xodigy-0,clip_working_area_clipped:false
G0X310.47Y310.41
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X309.16Y310.84
G1X308.80Y310.84
G1X308.59Y310.65
G1X308.59Y310.40
G1X308.77Y310.19
G1X309.01Y310.17
G1X309.07Y309.95
G1X308.83Y309.90
G1X308.57Y310.01
G1X308.43Y310.16
G1X308.31Y310.63
G1X308.46Y310.95
G1X308.89Y311.14
G1X310.30Y310.73
G1X310.02Y311.54
G1X310.21Y311.64
G1X310.65Y310.51
G1X310.47Y310.41
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne2,node:path,mb:color:#000000,mb:id:pathSlctbcdvne2,mb:clone_of:wa_xodigy-0,clip_working_area_clipped:false
G0X310.47Y310.41
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X309.16Y310.84
G1X308.80Y310.84
G1X308.59Y310.65
G1X308.59Y310.40
G1X308.77Y310.19
G1X309.01Y310.17
G1X309.07Y309.95
G1X308.83Y309.90
G1X308.57Y310.01
G1X308.43Y310.16
G1X308.31Y310.63
G1X308.46Y310.95
G1X308.89Y311.14
G1X310.30Y310.73
G1X310.02Y311.54
G1X310.21Y311.64
G1X310.65Y310.51
G1X310.47Y310.41
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne1,node:path,mb:color:#000000,mb:id:pathSlctbcdvne1,mb:clone_of:wa_zymoti-0,clip_working_area_clipped:false
G0X310.38Y308.97
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X310.20Y308.91
G1X309.88Y309.74
G1X310.07Y309.84
G1X310.38Y308.97
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne1,node:path,mb:color:#000000,mb:id:pathSlctbcdvne1,mb:clone_of:wa_zymoti-0,clip_working_area_clipped:false
G0X310.38Y308.97
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X310.20Y308.91
G1X309.88Y309.74
G1X310.07Y309.84
G1X310.38Y308.97
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne0,node:path,mb:color:#000000,mb:id:pathSlctbcdvne0,mb:clone_of:wa_sokuju-0,clip_working_area_clipped:false
G0X310.55Y307.38
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X309.39Y307.57
G1X309.28Y307.80
G1X310.32Y307.67
G1X310.17Y308.06
G1X310.31Y308.49
G1X310.72Y308.71
G1X311.15Y308.66
G1X311.36Y308.49
G1X311.49Y308.22
G1X311.52Y307.98
G1X311.45Y307.72
G1X311.07Y307.42
G1X310.55Y307.38
M05
G0X311.24Y308.19
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X311.06Y308.41
G1X310.72Y308.42
G1X310.46Y308.20
G1X310.46Y307.91
G1X310.64Y307.69
G1X310.98Y307.68
G1X311.24Y307.90
G1X311.24Y308.19
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne0,node:path,mb:color:#000000,mb:id:pathSlctbcdvne0,mb:clone_of:wa_sokuju-0,clip_working_area_clipped:false
G0X310.55Y307.38
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X309.39Y307.57
G1X309.28Y307.80
G1X310.32Y307.67
G1X310.17Y308.06
G1X310.31Y308.49
G1X310.72Y308.71
G1X311.15Y308.66
G1X311.36Y308.49
G1X311.49Y308.22
G1X311.52Y307.98
G1X311.45Y307.72
G1X311.07Y307.42
G1X310.55Y307.38
M05
G0X311.24Y308.19
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X311.06Y308.41
G1X310.72Y308.42
G1X310.46Y308.20
G1X310.46Y307.91
G1X310.64Y307.69
G1X310.98Y307.68
G1X311.24Y307.90
G1X311.24Y308.19
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndq,node:path,mb:color:#000000,mb:id:pathSlctbcdvndq,mb:clone_of:path698_6_,clip_working_area_clipped:false
G0X314.37Y303.80
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X317.62Y294.58
G1X317.53Y294.43
G1X316.74Y294.09
G1X316.32Y293.61
G1X316.18Y293.01
G1X316.36Y292.01
G1X316.27Y291.87
G1X314.21Y291.15
G1X314.06Y291.24
G1X310.13Y302.39
G1X310.22Y302.53
G1X314.12Y303.92
G1X314.29Y303.90
G1X314.37Y303.80
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndq,node:path,mb:color:#000000,mb:id:pathSlctbcdvndq,mb:clone_of:path698_6_,clip_working_area_clipped:false
G0X314.37Y303.80
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X317.62Y294.58
G1X317.53Y294.43
G1X316.74Y294.09
G1X316.32Y293.61
G1X316.18Y293.01
G1X316.36Y292.01
G1X316.27Y291.87
G1X314.21Y291.15
G1X314.06Y291.24
G1X310.13Y302.39
G1X310.22Y302.53
G1X314.12Y303.92
G1X314.29Y303.90
G1X314.37Y303.80
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndr,node:path,mb:color:#000000,mb:id:pathSlctbcdvndr,mb:clone_of:path702_5_,clip_working_area_clipped:false
G0X303.08Y299.80
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X306.33Y290.58
G1X306.24Y290.43
G1X305.45Y290.10
G1X305.03Y289.61
G1X304.89Y289.01
G1X305.07Y288.01
G1X304.98Y287.87
G1X302.92Y287.16
G1X302.77Y287.25
G1X298.84Y298.39
G1X298.93Y298.54
G1X302.83Y299.92
G1X303.00Y299.90
G1X303.08Y299.80
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndr,node:path,mb:color:#000000,mb:id:pathSlctbcdvndr,mb:clone_of:path702_5_,clip_working_area_clipped:false
G0X303.08Y299.80
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X306.33Y290.58
G1X306.24Y290.43
G1X305.45Y290.10
G1X305.03Y289.61
G1X304.89Y289.01
G1X305.07Y288.01
G1X304.98Y287.87
G1X302.92Y287.16
G1X302.77Y287.25
G1X298.84Y298.39
G1X298.93Y298.54
G1X302.83Y299.92
G1X303.00Y299.90
G1X303.08Y299.80
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndt,node:path,mb:color:#000000,mb:id:pathSlctbcdvndt,mb:clone_of:wa_hehuko-0,clip_working_area_clipped:false
G0X298.55Y303.60
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X298.91Y303.33
G1X298.63Y303.22
G1X298.24Y303.49
G1X298.14Y303.71
G1X300.17Y304.46
G1X300.28Y304.25
G1X298.55Y303.60
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndt,node:path,mb:color:#000000,mb:id:pathSlctbcdvndt,mb:clone_of:wa_hehuko-0,clip_working_area_clipped:false
G0X298.55Y303.60
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X298.91Y303.33
G1X298.63Y303.22
G1X298.24Y303.49
G1X298.14Y303.71
G1X300.17Y304.46
G1X300.28Y304.25
G1X298.55Y303.60
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndu,node:path,mb:color:#000000,mb:id:pathSlctbcdvndu,mb:clone_of:wa_tijulu-0,clip_working_area_clipped:false
G0X299.20Y305.01
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X299.02Y304.95
G1X298.69Y305.78
G1X298.89Y305.88
G1X299.20Y305.01
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndu,node:path,mb:color:#000000,mb:id:pathSlctbcdvndu,mb:clone_of:wa_tijulu-0,clip_working_area_clipped:false
G0X299.20Y305.01
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X299.02Y304.95
G1X298.69Y305.78
G1X298.89Y305.88
G1X299.20Y305.01
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndv,node:path,mb:color:#000000,mb:id:pathSlctbcdvndv,mb:clone_of:wa_tovypo-0,clip_working_area_clipped:false
G0X297.55Y306.41
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X297.92Y306.14
G1X297.63Y306.03
G1X297.25Y306.29
G1X297.15Y306.52
G1X299.18Y307.27
G1X299.29Y307.05
G1X297.55Y306.41
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndv,node:path,mb:color:#000000,mb:id:pathSlctbcdvndv,mb:clone_of:wa_tovypo-0,clip_working_area_clipped:false
G0X297.55Y306.41
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X297.92Y306.14
G1X297.63Y306.03
G1X297.25Y306.29
G1X297.15Y306.52
G1X299.18Y307.27
G1X299.29Y307.05
G1X297.55Y306.41
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndw,node:path,mb:color:#000000,mb:id:pathSlctbcdvndw,mb:clone_of:wa_cinegu-0,clip_working_area_clipped:false
G0X297.79Y307.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X296.63Y308.06
G1X296.52Y308.30
G1X297.56Y308.17
G1X297.41Y308.56
G1X297.55Y308.98
G1X297.96Y309.21
G1X298.39Y309.16
G1X298.60Y308.98
G1X298.73Y308.72
G1X298.76Y308.48
G1X298.69Y308.22
G1X298.31Y307.91
G1X297.79Y307.88
M05
G0X298.48Y308.68
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X298.30Y308.91
G1X297.96Y308.92
G1X297.70Y308.69
G1X297.70Y308.41
G1X297.88Y308.18
G1X298.22Y308.17
G1X298.48Y308.40
G1X298.48Y308.68
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndw,node:path,mb:color:#000000,mb:id:pathSlctbcdvndw,mb:clone_of:wa_cinegu-0,clip_working_area_clipped:false
G0X297.79Y307.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X296.63Y308.06
G1X296.52Y308.30
G1X297.56Y308.17
G1X297.41Y308.56
G1X297.55Y308.98
G1X297.96Y309.21
G1X298.39Y309.16
G1X298.60Y308.98
G1X298.73Y308.72
G1X298.76Y308.48
G1X298.69Y308.22
G1X298.31Y307.91
G1X297.79Y307.88
M05
G0X298.48Y308.68
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X298.30Y308.91
G1X297.96Y308.92
G1X297.70Y308.69
G1X297.70Y308.41
G1X297.88Y308.18
G1X298.22Y308.17
G1X298.48Y308.40
G1X298.48Y308.68
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnem,node:path,mb:color:#000000,mb:id:pathSlctbcdvnem,mb:clone_of:wa_somamy-0,clip_working_area_clipped:false
G0X299.39Y310.22
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X295.94Y319.92
G1X295.78Y319.98
G1X294.95Y319.74
G1X294.32Y319.85
G1X293.83Y320.23
G1X293.27Y321.17
G1X291.21Y320.48
G1X291.08Y320.27
G1X295.16Y308.72
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnem,node:path,mb:color:#000000,mb:id:pathSlctbcdvnem,mb:clone_of:wa_somamy-0,clip_working_area_clipped:false
G0X299.39Y310.22
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X295.94Y319.92
G1X295.78Y319.98
G1X294.95Y319.74
G1X294.32Y319.85
G1X293.83Y320.23
G1X293.27Y321.17
G1X291.21Y320.48
G1X291.08Y320.27
G1X295.16Y308.72
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndx,node:path,mb:color:#000000,mb:id:pathSlctbcdvndx,mb:clone_of:wa_vuvoke-0,clip_working_area_clipped:false
G0X297.65Y311.69
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X296.62Y311.27
G1X296.51Y311.13
G1X296.52Y310.89
G1X296.66Y310.71
G1X296.89Y310.66
G1X297.86Y310.99
G1X297.97Y310.78
G1X296.95Y310.36
G1X296.83Y310.22
G1X296.84Y309.98
G1X296.98Y309.79
G1X297.16Y309.74
G1X298.18Y310.07
G1X298.29Y309.86
G1X296.88Y309.32
G1X296.77Y309.54
G1X296.92Y309.63
G1X296.71Y309.75
G1X296.55Y310.07
G1X296.66Y310.47
G1X296.30Y310.77
G1X296.23Y311.21
G1X296.52Y311.54
G1X297.53Y311.90
G1X297.65Y311.69
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndx,node:path,mb:color:#000000,mb:id:pathSlctbcdvndx,mb:clone_of:wa_vuvoke-0,clip_working_area_clipped:false
G0X297.65Y311.69
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X296.62Y311.27
G1X296.51Y311.13
G1X296.52Y310.89
G1X296.66Y310.71
G1X296.89Y310.66
G1X297.86Y310.99
G1X297.97Y310.78
G1X296.95Y310.36
G1X296.83Y310.22
G1X296.84Y309.98
G1X296.98Y309.79
G1X297.16Y309.74
G1X298.18Y310.07
G1X298.29Y309.86
G1X296.88Y309.32
G1X296.77Y309.54
G1X296.92Y309.63
G1X296.71Y309.75
G1X296.55Y310.07
G1X296.66Y310.47
G1X296.30Y310.77
G1X296.23Y311.21
G1X296.52Y311.54
G1X297.53Y311.90
G1X297.65Y311.69
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndy,node:path,mb:color:#000000,mb:id:pathSlctbcdvndy,mb:clone_of:wa_gacita-0,clip_working_area_clipped:false
G0X296.73Y314.26
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X295.71Y313.84
G1X295.60Y313.70
G1X295.61Y313.46
G1X295.75Y313.28
G1X295.98Y313.23
G1X296.95Y313.56
G1X297.06Y313.35
G1X296.04Y312.93
G1X295.92Y312.79
G1X295.93Y312.55
G1X296.07Y312.36
G1X296.25Y312.31
G1X297.27Y312.65
G1X297.38Y312.43
G1X295.97Y311.90
G1X295.86Y312.11
G1X296.01Y312.20
G1X295.80Y312.32
G1X295.64Y312.64
G1X295.74Y313.05
G1X295.39Y313.34
G1X295.32Y313.78
G1X295.61Y314.11
G1X296.62Y314.48
G1X296.73Y314.26
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndy,node:path,mb:color:#000000,mb:id:pathSlctbcdvndy,mb:clone_of:wa_gacita-0,clip_working_area_clipped:false
G0X296.73Y314.26
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X295.71Y313.84
G1X295.60Y313.70
G1X295.61Y313.46
G1X295.75Y313.28
G1X295.98Y313.23
G1X296.95Y313.56
G1X297.06Y313.35
G1X296.04Y312.93
G1X295.92Y312.79
G1X295.93Y312.55
G1X296.07Y312.36
G1X296.25Y312.31
G1X297.27Y312.65
G1X297.38Y312.43
G1X295.97Y311.90
G1X295.86Y312.11
G1X296.01Y312.20
G1X295.80Y312.32
G1X295.64Y312.64
G1X295.74Y313.05
G1X295.39Y313.34
G1X295.32Y313.78
G1X295.61Y314.11
G1X296.62Y314.48
G1X296.73Y314.26
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne5,node:path,mb:color:#000000,mb:id:pathSlctbcdvne5,mb:clone_of:wa_fyxize-0,clip_working_area_clipped:false
G0X307.92Y318.22
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X306.90Y317.80
G1X306.78Y317.66
G1X306.79Y317.42
G1X306.93Y317.24
G1X307.16Y317.19
G1X308.13Y317.52
G1X308.24Y317.31
G1X307.22Y316.89
G1X307.11Y316.75
G1X307.11Y316.51
G1X307.26Y316.32
G1X307.43Y316.27
G1X308.46Y316.61
G1X308.57Y316.39
G1X307.15Y315.86
G1X307.04Y316.07
G1X307.19Y316.16
G1X306.98Y316.28
G1X306.82Y316.60
G1X306.93Y317.01
G1X306.58Y317.30
G1X306.51Y317.74
G1X306.80Y318.07
G1X307.81Y318.44
G1X307.92Y318.22
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne5,node:path,mb:color:#000000,mb:id:pathSlctbcdvne5,mb:clone_of:wa_fyxize-0,clip_working_area_clipped:false
G0X307.92Y318.22
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X306.90Y317.80
G1X306.78Y317.66
G1X306.79Y317.42
G1X306.93Y317.24
G1X307.16Y317.19
G1X308.13Y317.52
G1X308.24Y317.31
G1X307.22Y316.89
G1X307.11Y316.75
G1X307.11Y316.51
G1X307.26Y316.32
G1X307.43Y316.27
G1X308.46Y316.61
G1X308.57Y316.39
G1X307.15Y315.86
G1X307.04Y316.07
G1X307.19Y316.16
G1X306.98Y316.28
G1X306.82Y316.60
G1X306.93Y317.01
G1X306.58Y317.30
G1X306.51Y317.74
G1X306.80Y318.07
G1X307.81Y318.44
G1X307.92Y318.22
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvne4,node:path,mb:color:#000000,mb:id:pathSlctbcdvne4,mb:clone_of:wa_wulugi-0,clip_working_area_clipped:false
G0X308.83Y315.65
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X307.81Y315.23
G1X307.69Y315.09
G1X307.70Y314.85
G1X307.84Y314.67
G1X308.07Y314.62
G1X309.04Y314.95
G1X309.15Y314.74
G1X308.13Y314.32
G1X308.02Y314.18
G1X308.02Y313.94
G1X308.17Y313.75
G1X308.34Y313.70
G1X309.37Y314.03
G1X309.48Y313.82
G1X308.06Y313.28
G1X307.95Y313.50
G1X308.10Y313.59
G1X307.89Y313.71
G1X307.73Y314.03
G1X307.84Y314.43
G1X307.49Y314.73
G1X307.42Y315.17
G1X307.71Y315.50
G1X308.72Y315.86
G1X308.83Y315.65
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvne4,node:path,mb:color:#000000,mb:id:pathSlctbcdvne4,mb:clone_of:wa_wulugi-0,clip_working_area_clipped:false
G0X308.83Y315.65
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X307.81Y315.23
G1X307.69Y315.09
G1X307.70Y314.85
G1X307.84Y314.67
G1X308.07Y314.62
G1X309.04Y314.95
G1X309.15Y314.74
G1X308.13Y314.32
G1X308.02Y314.18
G1X308.02Y313.94
G1X308.17Y313.75
G1X308.34Y313.70
G1X309.37Y314.03
G1X309.48Y313.82
G1X308.06Y313.28
G1X307.95Y313.50
G1X308.10Y313.59
G1X307.89Y313.71
G1X307.73Y314.03
G1X307.84Y314.43
G1X307.49Y314.73
G1X307.42Y315.17
G1X307.71Y315.50
G1X308.72Y315.86
G1X308.83Y315.65
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndn,node:path,mb:color:#000000,mb:id:pathSlctbcdvndn,mb:clone_of:wa_zoxyhu-0,clip_working_area_clipped:false
G0X308.77Y274.11
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X307.68Y273.73
G1X306.86Y271.98
G1X308.60Y271.15
G1X309.69Y271.53
G1X308.46Y272.12
G1X346.22Y285.49
G1X345.64Y284.26
G1X346.73Y284.65
G1X347.55Y286.39
G1X345.81Y287.23
G1X344.72Y286.84
G1X345.95Y286.26
G1X308.19Y272.88
G1X308.77Y274.11
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndn,node:path,mb:color:#000000,mb:id:pathSlctbcdvndn,mb:clone_of:wa_zoxyhu-0,clip_working_area_clipped:false
G0X308.77Y274.11
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X307.68Y273.73
G1X306.86Y271.98
G1X308.60Y271.15
G1X309.69Y271.53
G1X308.46Y272.12
G1X346.22Y285.49
G1X345.64Y284.26
G1X346.73Y284.65
G1X347.55Y286.39
G1X345.81Y287.23
G1X344.72Y286.84
G1X345.95Y286.26
G1X308.19Y272.88
G1X308.77Y274.11
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnci,node:path,mb:color:#000000,mb:id:pathSlctbcdvnci,mb:clone_of:wa_wesomo-0,clip_working_area_clipped:false
G0X311.59Y270.52
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X311.97Y270.55
G1X312.32Y270.27
G1X312.81Y268.93
G1X313.05Y269.02
G1X313.17Y268.69
G1X312.93Y268.60
G1X313.14Y268.00
G1X312.71Y267.85
G1X312.50Y268.45
G1X312.09Y268.31
G1X311.97Y268.63
G1X312.38Y268.78
G1X311.89Y270.09
G1X311.74Y270.15
G1X311.47Y270.06
G1X311.34Y270.43
G1X311.59Y270.52
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnci,node:path,mb:color:#000000,mb:id:pathSlctbcdvnci,mb:clone_of:wa_wesomo-0,clip_working_area_clipped:false
G0X311.59Y270.52
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X311.97Y270.55
G1X312.32Y270.27
G1X312.81Y268.93
G1X313.05Y269.02
G1X313.17Y268.69
G1X312.93Y268.60
G1X313.14Y268.00
G1X312.71Y267.85
G1X312.50Y268.45
G1X312.09Y268.31
G1X311.97Y268.63
G1X312.38Y268.78
G1X311.89Y270.09
G1X311.74Y270.15
G1X311.47Y270.06
G1X311.34Y270.43
G1X311.59Y270.52
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnch,node:path,mb:color:#000000,mb:id:pathSlctbcdvnch,mb:clone_of:wa_cekixy-0,clip_working_area_clipped:false
G0X313.31Y271.13
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X313.85Y269.67
G1X314.10Y269.49
G1X314.36Y269.51
G1X314.58Y269.66
G1X314.67Y269.97
G1X314.18Y271.43
G1X314.60Y271.58
G1X315.66Y268.61
G1X315.23Y268.45
G1X314.85Y269.53
G1X314.63Y269.23
G1X314.28Y269.06
G1X313.91Y269.05
G1X313.59Y269.24
G1X313.38Y269.57
G1X312.88Y270.98
G1X313.31Y271.13
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnch,node:path,mb:color:#000000,mb:id:pathSlctbcdvnch,mb:clone_of:wa_cekixy-0,clip_working_area_clipped:false
G0X313.31Y271.13
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X313.85Y269.67
G1X314.10Y269.49
G1X314.36Y269.51
G1X314.58Y269.66
G1X314.67Y269.97
G1X314.18Y271.43
G1X314.60Y271.58
G1X315.66Y268.61
G1X315.23Y268.45
G1X314.85Y269.53
G1X314.63Y269.23
G1X314.28Y269.06
G1X313.91Y269.05
G1X313.59Y269.24
G1X313.38Y269.57
G1X312.88Y270.98
G1X313.31Y271.13
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncg,node:path,mb:color:#000000,mb:id:pathSlctbcdvncg,mb:clone_of:wa_nodewi-0,clip_working_area_clipped:false
G0X315.88Y273.03
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X316.36Y273.11
G1X316.72Y273.01
G1X316.55Y272.65
G1X316.13Y272.70
G1X315.76Y272.49
G1X315.67Y272.15
G1X315.81Y271.68
G1X315.96Y271.93
G1X316.27Y272.12
G1X316.63Y272.17
G1X316.89Y272.09
G1X317.27Y271.64
G1X317.52Y270.78
G1X317.47Y270.43
G1X317.25Y270.14
G1X316.78Y269.97
G1X316.37Y270.08
G1X316.45Y269.85
G1X316.03Y269.70
G1X315.22Y272.11
G1X315.35Y272.64
G1X315.59Y272.88
G1X315.88Y273.03
M05
G0X316.76Y270.36
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X316.97Y270.50
G1X317.05Y270.66
G1X316.96Y271.18
G1X316.70Y271.64
G1X316.54Y271.72
G1X316.29Y271.69
G1X316.08Y271.56
G1X316.01Y271.40
G1X316.10Y270.88
G1X316.36Y270.41
G1X316.51Y270.34
G1X316.76Y270.36
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncg,node:path,mb:color:#000000,mb:id:pathSlctbcdvncg,mb:clone_of:wa_nodewi-0,clip_working_area_clipped:false
G0X315.88Y273.03
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X316.36Y273.11
G1X316.72Y273.01
G1X316.55Y272.65
G1X316.13Y272.70
G1X315.76Y272.49
G1X315.67Y272.15
G1X315.81Y271.68
G1X315.96Y271.93
G1X316.27Y272.12
G1X316.63Y272.17
G1X316.89Y272.09
G1X317.27Y271.64
G1X317.52Y270.78
G1X317.47Y270.43
G1X317.25Y270.14
G1X316.78Y269.97
G1X316.37Y270.08
G1X316.45Y269.85
G1X316.03Y269.70
G1X315.22Y272.11
G1X315.35Y272.64
G1X315.59Y272.88
G1X315.88Y273.03
M05
G0X316.76Y270.36
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X316.97Y270.50
G1X317.05Y270.66
G1X316.96Y271.18
G1X316.70Y271.64
G1X316.54Y271.72
G1X316.29Y271.69
G1X316.08Y271.56
G1X316.01Y271.40
G1X316.10Y270.88
G1X316.36Y270.41
G1X316.51Y270.34
G1X316.76Y270.36
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncf,node:path,mb:color:#000000,mb:id:pathSlctbcdvncf,mb:clone_of:wa_kuzobo-0,clip_working_area_clipped:false
G0X318.92Y270.25
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X319.08Y269.80
G1X318.62Y269.64
G1X318.46Y270.09
G1X318.92Y270.25
M05
G0X318.00Y272.79
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.76Y270.67
G1X318.33Y270.52
G1X317.58Y272.64
G1X318.00Y272.79
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncf,node:path,mb:color:#000000,mb:id:pathSlctbcdvncf,mb:clone_of:wa_kuzobo-0,clip_working_area_clipped:false
G0X318.92Y270.25
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X319.08Y269.80
G1X318.62Y269.64
G1X318.46Y270.09
G1X318.92Y270.25
M05
G0X318.00Y272.79
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X318.76Y270.67
G1X318.33Y270.52
G1X317.58Y272.64
G1X318.00Y272.79
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnce,node:path,mb:color:#000000,mb:id:pathSlctbcdvnce,mb:clone_of:wa_xawumo-0,clip_working_area_clipped:false
G0X320.28Y272.54
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X320.12Y272.81
G1X319.91Y272.96
G1X319.43Y272.90
G1X319.09Y272.54
G1X318.73Y272.70
G1X318.85Y272.91
G1X319.35Y273.29
G1X319.67Y273.38
G1X320.01Y273.37
G1X320.46Y273.09
G1X320.76Y272.50
G1X320.83Y271.86
G1X320.59Y271.38
G1X320.03Y271.11
G1X319.74Y271.11
G1X319.41Y271.25
G1X319.11Y271.57
G1X318.90Y272.05
G1X320.28Y272.54
M05
G0X319.59Y271.64
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X319.91Y271.49
G1X320.28Y271.62
G1X320.42Y271.84
G1X320.38Y272.24
G1X319.43Y271.90
G1X319.59Y271.64
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnce,node:path,mb:color:#000000,mb:id:pathSlctbcdvnce,mb:clone_of:wa_xawumo-0,clip_working_area_clipped:false
G0X320.28Y272.54
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X320.12Y272.81
G1X319.91Y272.96
G1X319.43Y272.90
G1X319.09Y272.54
G1X318.73Y272.70
G1X318.85Y272.91
G1X319.35Y273.29
G1X319.67Y273.38
G1X320.01Y273.37
G1X320.46Y273.09
G1X320.76Y272.50
G1X320.83Y271.86
G1X320.59Y271.38
G1X320.03Y271.11
G1X319.74Y271.11
G1X319.41Y271.25
G1X319.11Y271.57
G1X318.90Y272.05
G1X320.28Y272.54
M05
G0X319.59Y271.64
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X319.91Y271.49
G1X320.28Y271.62
G1X320.42Y271.84
G1X320.38Y272.24
G1X319.43Y271.90
G1X319.59Y271.64
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncd,node:path,mb:color:#000000,mb:id:pathSlctbcdvncd,mb:clone_of:wa_mezugo-0,clip_working_area_clipped:false
G0X321.34Y273.97
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.88Y272.52
G1X322.13Y272.33
G1X322.40Y272.36
G1X322.62Y272.51
G1X322.71Y272.81
G1X322.21Y274.28
G1X322.64Y274.43
G1X323.69Y271.45
G1X323.26Y271.30
G1X322.89Y272.37
G1X322.66Y272.07
G1X322.31Y271.90
G1X321.94Y271.90
G1X321.62Y272.08
G1X321.41Y272.41
G1X320.92Y273.82
G1X321.34Y273.97
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncd,node:path,mb:color:#000000,mb:id:pathSlctbcdvncd,mb:clone_of:wa_mezugo-0,clip_working_area_clipped:false
G0X321.34Y273.97
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X321.88Y272.52
G1X322.13Y272.33
G1X322.40Y272.36
G1X322.62Y272.51
G1X322.71Y272.81
G1X322.21Y274.28
G1X322.64Y274.43
G1X323.69Y271.45
G1X323.26Y271.30
G1X322.89Y272.37
G1X322.66Y272.07
G1X322.31Y271.90
G1X321.94Y271.90
G1X321.62Y272.08
G1X321.41Y272.41
G1X320.92Y273.82
G1X321.34Y273.97
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncc,node:path,mb:color:#000000,mb:id:pathSlctbcdvncc,mb:clone_of:wa_kyzoba-0,clip_working_area_clipped:false
G0X324.44Y275.07
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X324.81Y275.10
G1X325.17Y274.81
G1X325.66Y273.48
G1X325.90Y273.56
G1X326.02Y273.24
G1X325.77Y273.15
G1X325.99Y272.55
G1X325.56Y272.39
G1X325.35Y273.00
G1X324.94Y272.86
G1X324.82Y273.18
G1X325.23Y273.33
G1X324.74Y274.64
G1X324.59Y274.70
G1X324.31Y274.61
G1X324.18Y274.98
G1X324.44Y275.07
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncc,node:path,mb:color:#000000,mb:id:pathSlctbcdvncc,mb:clone_of:wa_kyzoba-0,clip_working_area_clipped:false
G0X324.44Y275.07
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X324.81Y275.10
G1X325.17Y274.81
G1X325.66Y273.48
G1X325.90Y273.56
G1X326.02Y273.24
G1X325.77Y273.15
G1X325.99Y272.55
G1X325.56Y272.39
G1X325.35Y273.00
G1X324.94Y272.86
G1X324.82Y273.18
G1X325.23Y273.33
G1X324.74Y274.64
G1X324.59Y274.70
G1X324.31Y274.61
G1X324.18Y274.98
G1X324.44Y275.07
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncb,node:path,mb:color:#000000,mb:id:pathSlctbcdvncb,mb:clone_of:wa_gykexy-0,clip_working_area_clipped:false
G0X326.25Y275.74
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X326.68Y275.80
G1X327.09Y275.67
G1X327.38Y275.39
G1X327.61Y274.92
G1X327.68Y274.44
G1X327.58Y274.02
G1X327.36Y273.76
G1X326.97Y273.55
G1X326.59Y273.50
G1X326.22Y273.62
G1X326.41Y274.01
G1X326.84Y273.93
G1X327.02Y274.02
G1X327.20Y274.23
G1X327.21Y274.66
G1X326.97Y275.20
G1X326.58Y275.39
G1X326.26Y275.29
G1X326.05Y275.01
G1X325.66Y275.19
G1X325.91Y275.55
G1X326.25Y275.74
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncb,node:path,mb:color:#000000,mb:id:pathSlctbcdvncb,mb:clone_of:wa_gykexy-0,clip_working_area_clipped:false
G0X326.25Y275.74
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X326.68Y275.80
G1X327.09Y275.67
G1X327.38Y275.39
G1X327.61Y274.92
G1X327.68Y274.44
G1X327.58Y274.02
G1X327.36Y273.76
G1X326.97Y273.55
G1X326.59Y273.50
G1X326.22Y273.62
G1X326.41Y274.01
G1X326.84Y273.93
G1X327.02Y274.02
G1X327.20Y274.23
G1X327.21Y274.66
G1X326.97Y275.20
G1X326.58Y275.39
G1X326.26Y275.29
G1X326.05Y275.01
G1X325.66Y275.19
G1X325.91Y275.55
G1X326.25Y275.74
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnca,node:path,mb:color:#000000,mb:id:pathSlctbcdvnca,mb:clone_of:wa_wigife-0,clip_working_area_clipped:false
G0X329.37Y275.76
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.22Y276.03
G1X329.00Y276.18
G1X328.52Y276.12
G1X328.19Y275.76
G1X327.82Y275.92
G1X327.94Y276.13
G1X328.44Y276.51
G1X328.77Y276.60
G1X329.10Y276.59
G1X329.55Y276.31
G1X329.86Y275.72
G1X329.93Y275.08
G1X329.69Y274.60
G1X329.12Y274.33
G1X328.84Y274.33
G1X328.50Y274.47
G1X328.21Y274.79
G1X328.00Y275.27
G1X329.37Y275.76
M05
G0X328.69Y274.86
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.01Y274.71
G1X329.37Y274.84
G1X329.51Y275.07
G1X329.48Y275.46
G1X328.53Y275.13
G1X328.69Y274.86
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnca,node:path,mb:color:#000000,mb:id:pathSlctbcdvnca,mb:clone_of:wa_wigife-0,clip_working_area_clipped:false
G0X329.37Y275.76
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.22Y276.03
G1X329.00Y276.18
G1X328.52Y276.12
G1X328.19Y275.76
G1X327.82Y275.92
G1X327.94Y276.13
G1X328.44Y276.51
G1X328.77Y276.60
G1X329.10Y276.59
G1X329.55Y276.31
G1X329.86Y275.72
G1X329.93Y275.08
G1X329.69Y274.60
G1X329.12Y274.33
G1X328.84Y274.33
G1X328.50Y274.47
G1X328.21Y274.79
G1X328.00Y275.27
G1X329.37Y275.76
M05
G0X328.69Y274.86
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.01Y274.71
G1X329.37Y274.84
G1X329.51Y275.07
G1X329.48Y275.46
G1X328.53Y275.13
G1X328.69Y274.86
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc8,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc8,mb:clone_of:wa_qegese-0,clip_working_area_clipped:false
G0X331.33Y277.33
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.56Y277.59
G1X331.83Y277.71
G1X332.11Y277.75
G1X332.44Y277.65
G1X332.36Y277.87
G1X332.77Y278.02
G1X333.83Y275.04
G1X333.40Y274.89
G1X333.02Y275.96
G1X332.80Y275.65
G1X332.45Y275.49
G1X332.10Y275.49
G1X331.79Y275.66
G1X331.53Y276.05
G1X331.33Y276.59
G1X331.27Y277.02
G1X331.33Y277.33
M05
G0X332.53Y275.95
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.71Y276.05
G1X332.82Y276.26
G1X332.72Y276.81
G1X332.42Y277.32
G1X332.27Y277.38
G1X332.03Y277.36
G1X331.86Y277.26
G1X331.74Y277.04
G1X331.84Y276.49
G1X332.14Y275.99
G1X332.29Y275.92
G1X332.53Y275.95
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc8,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc8,mb:clone_of:wa_qegese-0,clip_working_area_clipped:false
G0X331.33Y277.33
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.56Y277.59
G1X331.83Y277.71
G1X332.11Y277.75
G1X332.44Y277.65
G1X332.36Y277.87
G1X332.77Y278.02
G1X333.83Y275.04
G1X333.40Y274.89
G1X333.02Y275.96
G1X332.80Y275.65
G1X332.45Y275.49
G1X332.10Y275.49
G1X331.79Y275.66
G1X331.53Y276.05
G1X331.33Y276.59
G1X331.27Y277.02
G1X331.33Y277.33
M05
G0X332.53Y275.95
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.71Y276.05
G1X332.82Y276.26
G1X332.72Y276.81
G1X332.42Y277.32
G1X332.27Y277.38
G1X332.03Y277.36
G1X331.86Y277.26
G1X331.74Y277.04
G1X331.84Y276.49
G1X332.14Y275.99
G1X332.29Y275.92
G1X332.53Y275.95
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc7,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc7,mb:clone_of:wa_vunige-0,clip_working_area_clipped:false
G0X333.68Y278.09
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.90Y278.38
G1X334.29Y278.58
G1X334.65Y278.62
G1X335.07Y278.47
G1X335.35Y278.13
G1X335.59Y277.47
G1X335.60Y277.05
G1X335.45Y276.72
G1X335.20Y276.49
G1X334.83Y276.35
G1X334.48Y276.35
G1X334.15Y276.49
G1X333.91Y276.77
G1X333.68Y277.32
G1X333.61Y277.70
G1X333.68Y278.09
M05
G0X334.51Y276.78
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X334.68Y276.74
G1X334.95Y276.81
G1X335.09Y276.93
G1X335.17Y277.17
G1X334.95Y277.92
G1X334.79Y278.12
G1X334.55Y278.21
G1X334.20Y278.09
G1X334.06Y277.78
G1X334.23Y277.12
G1X334.51Y276.78
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc7,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc7,mb:clone_of:wa_vunige-0,clip_working_area_clipped:false
G0X333.68Y278.09
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.90Y278.38
G1X334.29Y278.58
G1X334.65Y278.62
G1X335.07Y278.47
G1X335.35Y278.13
G1X335.59Y277.47
G1X335.60Y277.05
G1X335.45Y276.72
G1X335.20Y276.49
G1X334.83Y276.35
G1X334.48Y276.35
G1X334.15Y276.49
G1X333.91Y276.77
G1X333.68Y277.32
G1X333.61Y277.70
G1X333.68Y278.09
M05
G0X334.51Y276.78
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X334.68Y276.74
G1X334.95Y276.81
G1X335.09Y276.93
G1X335.17Y277.17
G1X334.95Y277.92
G1X334.79Y278.12
G1X334.55Y278.21
G1X334.20Y278.09
G1X334.06Y277.78
G1X334.23Y277.12
G1X334.51Y276.78
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc6,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc6,mb:clone_of:wa_pybylu-0,clip_working_area_clipped:false
G0X337.20Y279.59
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X337.38Y279.08
G1X336.87Y278.90
G1X336.69Y279.41
G1X337.20Y279.59
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc6,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc6,mb:clone_of:wa_pybylu-0,clip_working_area_clipped:false
G0X337.20Y279.59
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X337.38Y279.08
G1X336.87Y278.90
G1X336.69Y279.41
G1X337.20Y279.59
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc5,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc5,mb:clone_of:wa_jagoky-0,clip_working_area_clipped:false
G0X338.13Y279.92
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X338.83Y279.35
G1X339.03Y280.23
G1X339.54Y280.42
G1X339.20Y279.07
G1X340.26Y278.28
G1X339.75Y278.10
G1X339.08Y278.64
G1X338.92Y277.81
G1X338.40Y277.62
G1X338.73Y278.91
G1X337.62Y279.74
G1X338.13Y279.92
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc5,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc5,mb:clone_of:wa_jagoky-0,clip_working_area_clipped:false
G0X338.13Y279.92
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X338.83Y279.35
G1X339.03Y280.23
G1X339.54Y280.42
G1X339.20Y279.07
G1X340.26Y278.28
G1X339.75Y278.10
G1X339.08Y278.64
G1X338.92Y277.81
G1X338.40Y277.62
G1X338.73Y278.91
G1X337.62Y279.74
G1X338.13Y279.92
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc4,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc4,mb:clone_of:wa_demazu-0,clip_working_area_clipped:false
G0X340.35Y280.70
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X340.42Y280.51
G1X340.71Y280.84
G1X341.21Y281.00
G1X341.46Y280.97
G1X341.69Y280.83
G1X341.90Y280.45
G1X341.83Y280.01
G1X341.52Y279.74
G1X340.79Y279.47
G1X340.96Y279.12
G1X341.18Y279.03
G1X341.64Y279.18
G1X341.84Y279.46
G1X342.21Y279.29
G1X341.99Y278.95
G1X341.67Y278.76
G1X341.22Y278.63
G1X340.93Y278.64
G1X340.63Y278.81
G1X340.45Y279.09
G1X339.93Y280.55
G1X340.35Y280.70
M05
G0X340.69Y279.77
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X341.38Y280.05
G1X341.48Y280.29
G1X341.37Y280.53
G1X341.07Y280.58
G1X340.70Y280.40
G1X340.58Y280.14
G1X340.69Y279.77
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc4,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc4,mb:clone_of:wa_demazu-0,clip_working_area_clipped:false
G0X340.35Y280.70
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X340.42Y280.51
G1X340.71Y280.84
G1X341.21Y281.00
G1X341.46Y280.97
G1X341.69Y280.83
G1X341.90Y280.45
G1X341.83Y280.01
G1X341.52Y279.74
G1X340.79Y279.47
G1X340.96Y279.12
G1X341.18Y279.03
G1X341.64Y279.18
G1X341.84Y279.46
G1X342.21Y279.29
G1X341.99Y278.95
G1X341.67Y278.76
G1X341.22Y278.63
G1X340.93Y278.64
G1X340.63Y278.81
G1X340.45Y279.09
G1X339.93Y280.55
G1X340.35Y280.70
M05
G0X340.69Y279.77
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X341.38Y280.05
G1X341.48Y280.29
G1X341.37Y280.53
G1X341.07Y280.58
G1X340.70Y280.40
G1X340.58Y280.14
G1X340.69Y279.77
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc3,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc3,mb:clone_of:wa_dalime-0,clip_working_area_clipped:false
G0X342.57Y281.49
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X343.11Y280.04
G1X343.36Y279.85
G1X343.63Y279.88
G1X343.89Y280.09
G1X343.93Y280.37
G1X343.44Y281.80
G1X343.87Y281.95
G1X344.40Y280.49
G1X344.66Y280.31
G1X344.92Y280.33
G1X345.14Y280.48
G1X345.23Y280.79
G1X344.73Y282.25
G1X345.16Y282.41
G1X345.91Y280.28
G1X345.49Y280.14
G1X345.42Y280.35
G1X345.19Y280.05
G1X344.74Y279.86
G1X344.47Y279.88
G1X344.22Y280.01
G1X344.06Y279.72
G1X343.76Y279.50
G1X343.47Y279.41
G1X343.10Y279.45
G1X342.90Y279.57
G1X342.69Y279.84
G1X342.15Y281.34
G1X342.57Y281.49
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc3,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc3,mb:clone_of:wa_dalime-0,clip_working_area_clipped:false
G0X342.57Y281.49
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X343.11Y280.04
G1X343.36Y279.85
G1X343.63Y279.88
G1X343.89Y280.09
G1X343.93Y280.37
G1X343.44Y281.80
G1X343.87Y281.95
G1X344.40Y280.49
G1X344.66Y280.31
G1X344.92Y280.33
G1X345.14Y280.48
G1X345.23Y280.79
G1X344.73Y282.25
G1X345.16Y282.41
G1X345.91Y280.28
G1X345.49Y280.14
G1X345.42Y280.35
G1X345.19Y280.05
G1X344.74Y279.86
G1X344.47Y279.88
G1X344.22Y280.01
G1X344.06Y279.72
G1X343.76Y279.50
G1X343.47Y279.41
G1X343.10Y279.45
G1X342.90Y279.57
G1X342.69Y279.84
G1X342.15Y281.34
G1X342.57Y281.49
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnc9,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc9,mb:clone_of:wa_jivuqo-0,clip_working_area_clipped:false
G0X330.31Y278.12
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.57Y278.22
G1X330.70Y277.85
G1X330.39Y277.71
G1X330.35Y277.56
G1X331.21Y275.08
G1X330.79Y274.93
G1X329.89Y277.52
G1X329.97Y277.87
G1X330.31Y278.12
M05
G0X331.37Y274.66
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.53Y274.21
G1X331.08Y274.05
G1X330.92Y274.50
G1X331.37Y274.66
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnc9,node:path,mb:color:#000000,mb:id:pathSlctbcdvnc9,mb:clone_of:wa_jivuqo-0,clip_working_area_clipped:false
G0X330.31Y278.12
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.57Y278.22
G1X330.70Y277.85
G1X330.39Y277.71
G1X330.35Y277.56
G1X331.21Y275.08
G1X330.79Y274.93
G1X329.89Y277.52
G1X329.97Y277.87
G1X330.31Y278.12
M05
G0X331.37Y274.66
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.53Y274.21
G1X331.08Y274.05
G1X330.92Y274.50
G1X331.37Y274.66
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd7,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd7,mb:clone_of:path629_6_,clip_working_area_clipped:false
G0X341.72Y244.94
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X341.80Y244.71
G1X342.03Y245.02
G1X342.43Y245.22
G1X342.85Y245.23
G1X343.17Y245.05
G1X343.42Y244.66
G1X343.96Y243.13
G1X343.49Y242.97
G1X342.92Y244.54
G1X342.70Y244.73
G1X342.35Y244.73
G1X342.07Y244.51
G1X342.01Y244.22
G1X342.55Y242.63
G1X342.08Y242.47
G1X341.27Y244.78
G1X341.72Y244.94
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd7,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd7,mb:clone_of:path629_6_,clip_working_area_clipped:false
G0X341.72Y244.94
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X341.80Y244.71
G1X342.03Y245.02
G1X342.43Y245.22
G1X342.85Y245.23
G1X343.17Y245.05
G1X343.42Y244.66
G1X343.96Y243.13
G1X343.49Y242.97
G1X342.92Y244.54
G1X342.70Y244.73
G1X342.35Y244.73
G1X342.07Y244.51
G1X342.01Y244.22
G1X342.55Y242.63
G1X342.08Y242.47
G1X341.27Y244.78
G1X341.72Y244.94
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd8,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd8,mb:clone_of:path631_6_,clip_working_area_clipped:false
G0X339.77Y244.28
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X340.34Y244.40
G1X340.86Y244.29
G1X340.66Y243.88
G1X340.23Y243.96
G1X339.66Y243.76
G1X339.50Y243.47
G1X339.62Y243.25
G1X339.80Y243.20
G1X340.47Y243.36
G1X340.81Y243.34
G1X341.10Y243.15
G1X341.23Y242.88
G1X341.24Y242.54
G1X341.07Y242.22
G1X340.79Y242.00
G1X340.39Y241.85
G1X340.04Y241.80
G1X339.69Y241.85
G1X339.83Y242.27
G1X340.26Y242.24
G1X340.67Y242.41
G1X340.79Y242.63
G1X340.71Y242.86
G1X340.49Y242.92
G1X339.80Y242.77
G1X339.46Y242.79
G1X339.18Y242.99
G1X339.04Y243.31
G1X339.03Y243.59
G1X339.19Y243.91
G1X339.77Y244.28
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd8,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd8,mb:clone_of:path631_6_,clip_working_area_clipped:false
G0X339.77Y244.28
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X340.34Y244.40
G1X340.86Y244.29
G1X340.66Y243.88
G1X340.23Y243.96
G1X339.66Y243.76
G1X339.50Y243.47
G1X339.62Y243.25
G1X339.80Y243.20
G1X340.47Y243.36
G1X340.81Y243.34
G1X341.10Y243.15
G1X341.23Y242.88
G1X341.24Y242.54
G1X341.07Y242.22
G1X340.79Y242.00
G1X340.39Y241.85
G1X340.04Y241.80
G1X339.69Y241.85
G1X339.83Y242.27
G1X340.26Y242.24
G1X340.67Y242.41
G1X340.79Y242.63
G1X340.71Y242.86
G1X340.49Y242.92
G1X339.80Y242.77
G1X339.46Y242.79
G1X339.18Y242.99
G1X339.04Y243.31
G1X339.03Y243.59
G1X339.19Y243.91
G1X339.77Y244.28
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd9,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd9,mb:clone_of:path633_6_,clip_working_area_clipped:false
G0X336.46Y243.08
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X336.88Y243.11
G1X337.24Y242.83
G1X337.79Y241.35
G1X338.06Y241.44
G1X338.18Y241.09
G1X337.92Y240.99
G1X338.15Y240.33
G1X337.69Y240.17
G1X337.45Y240.83
G1X337.00Y240.67
G1X336.88Y241.03
G1X337.33Y241.19
G1X336.80Y242.60
G1X336.66Y242.68
G1X336.33Y242.59
G1X336.19Y242.98
G1X336.46Y243.08
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd9,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd9,mb:clone_of:path633_6_,clip_working_area_clipped:false
G0X336.46Y243.08
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X336.88Y243.11
G1X337.24Y242.83
G1X337.79Y241.35
G1X338.06Y241.44
G1X338.18Y241.09
G1X337.92Y240.99
G1X338.15Y240.33
G1X337.69Y240.17
G1X337.45Y240.83
G1X337.00Y240.67
G1X336.88Y241.03
G1X337.33Y241.19
G1X336.80Y242.60
G1X336.66Y242.68
G1X336.33Y242.59
G1X336.19Y242.98
G1X336.46Y243.08
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnda,node:path,mb:color:#000000,mb:id:pathSlctbcdvnda,mb:clone_of:path635_6_,clip_working_area_clipped:false
G0X334.16Y241.99
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X334.43Y242.33
G1X334.86Y242.54
G1X335.30Y242.56
G1X335.69Y242.38
G1X336.01Y241.97
G1X336.24Y241.30
G1X336.24Y240.83
G1X336.05Y240.44
G1X335.75Y240.21
G1X335.32Y240.08
G1X334.91Y240.12
G1X334.61Y240.30
G1X334.33Y240.67
G1X334.14Y241.19
G1X334.07Y241.63
G1X334.16Y241.99
M05
G0X335.05Y240.57
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X335.24Y240.52
G1X335.54Y240.60
G1X335.68Y240.72
G1X335.78Y240.97
G1X335.72Y241.35
G1X335.53Y241.83
G1X335.36Y242.03
G1X335.10Y242.12
G1X334.74Y242.00
G1X334.56Y241.63
G1X334.77Y240.90
G1X335.05Y240.57
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnda,node:path,mb:color:#000000,mb:id:pathSlctbcdvnda,mb:clone_of:path635_6_,clip_working_area_clipped:false
G0X334.16Y241.99
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X334.43Y242.33
G1X334.86Y242.54
G1X335.30Y242.56
G1X335.69Y242.38
G1X336.01Y241.97
G1X336.24Y241.30
G1X336.24Y240.83
G1X336.05Y240.44
G1X335.75Y240.21
G1X335.32Y240.08
G1X334.91Y240.12
G1X334.61Y240.30
G1X334.33Y240.67
G1X334.14Y241.19
G1X334.07Y241.63
G1X334.16Y241.99
M05
G0X335.05Y240.57
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X335.24Y240.52
G1X335.54Y240.60
G1X335.68Y240.72
G1X335.78Y240.97
G1X335.72Y241.35
G1X335.53Y241.83
G1X335.36Y242.03
G1X335.10Y242.12
G1X334.74Y242.00
G1X334.56Y241.63
G1X334.77Y240.90
G1X335.05Y240.57
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndb,node:path,mb:color:#000000,mb:id:pathSlctbcdvndb,mb:clone_of:path637_6_,clip_working_area_clipped:false
G0X331.70Y241.12
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.97Y241.46
G1X332.41Y241.67
G1X332.85Y241.69
G1X333.24Y241.51
G1X333.56Y241.10
G1X333.79Y240.43
G1X333.79Y239.97
G1X333.60Y239.58
G1X333.29Y239.34
G1X332.87Y239.21
G1X332.46Y239.25
G1X332.16Y239.43
G1X331.88Y239.81
G1X331.68Y240.33
G1X331.62Y240.76
G1X331.70Y241.12
M05
G0X332.60Y239.70
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.79Y239.65
G1X333.09Y239.73
G1X333.23Y239.86
G1X333.32Y240.10
G1X333.27Y240.48
G1X333.08Y240.96
G1X332.91Y241.16
G1X332.65Y241.25
G1X332.29Y241.14
G1X332.11Y240.76
G1X332.32Y240.03
G1X332.60Y239.70
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndb,node:path,mb:color:#000000,mb:id:pathSlctbcdvndb,mb:clone_of:path637_6_,clip_working_area_clipped:false
G0X331.70Y241.12
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X331.97Y241.46
G1X332.41Y241.67
G1X332.85Y241.69
G1X333.24Y241.51
G1X333.56Y241.10
G1X333.79Y240.43
G1X333.79Y239.97
G1X333.60Y239.58
G1X333.29Y239.34
G1X332.87Y239.21
G1X332.46Y239.25
G1X332.16Y239.43
G1X331.88Y239.81
G1X331.68Y240.33
G1X331.62Y240.76
G1X331.70Y241.12
M05
G0X332.60Y239.70
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X332.79Y239.65
G1X333.09Y239.73
G1X333.23Y239.86
G1X333.32Y240.10
G1X333.27Y240.48
G1X333.08Y240.96
G1X332.91Y241.16
G1X332.65Y241.25
G1X332.29Y241.14
G1X332.11Y240.76
G1X332.32Y240.03
G1X332.60Y239.70
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndc,node:path,mb:color:#000000,mb:id:pathSlctbcdvndc,mb:clone_of:path639_6_,clip_working_area_clipped:false
G0X330.09Y240.83
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.52Y240.86
G1X330.87Y240.59
G1X331.88Y237.80
G1X331.41Y237.64
G1X330.48Y240.27
G1X330.30Y240.42
G1X329.95Y240.33
G1X329.80Y240.72
G1X330.09Y240.83
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndc,node:path,mb:color:#000000,mb:id:pathSlctbcdvndc,mb:clone_of:path639_6_,clip_working_area_clipped:false
G0X330.09Y240.83
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X330.52Y240.86
G1X330.87Y240.59
G1X331.88Y237.80
G1X331.41Y237.64
G1X330.48Y240.27
G1X330.30Y240.42
G1X329.95Y240.33
G1X329.80Y240.72
G1X330.09Y240.83
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndh,node:path,mb:color:#000000,mb:id:pathSlctbcdvndh,mb:clone_of:path654_6_,clip_working_area_clipped:false
G0X333.39Y230.94
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X335.49Y225.02
G1X335.80Y224.69
G1X336.31Y224.50
G1X336.59Y223.73
G1X336.29Y223.22
G1X336.29Y222.76
G1X338.36Y216.91
G1X338.54Y216.79
G1X339.03Y216.97
G1X339.15Y217.04
G1X339.23Y217.46
G1X339.36Y217.63
G1X342.03Y219.42
G1X342.19Y219.75
G1X340.78Y223.68
G1X340.41Y223.92
G1X337.77Y224.36
G1X337.62Y224.74
G1X339.40Y226.75
G1X339.54Y227.12
G1X339.50Y227.41
G1X338.23Y230.99
G1X338.09Y231.19
G1X337.83Y231.27
G1X334.60Y230.99
G1X334.08Y231.31
G1X333.42Y231.10
G1X333.39Y230.94
M05
G0X337.25Y223.13
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X339.78Y223.42
G1X340.07Y223.39
G1X340.32Y223.24
G1X340.50Y223.01
G1X341.45Y220.31
G1X341.48Y220.03
G1X341.33Y219.68
G1X338.91Y218.30
G1X338.67Y218.26
G1X338.42Y218.37
G1X338.29Y218.58
G1X336.87Y222.60
G1X336.95Y222.99
G1X337.25Y223.13
M05
G0X334.72Y230.29
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X337.18Y230.74
G1X337.47Y230.72
G1X337.72Y230.59
G1X337.89Y230.36
G1X338.85Y227.67
G1X338.88Y227.38
G1X338.74Y227.02
G1X336.37Y225.45
G1X336.14Y225.40
G1X335.90Y225.50
G1X335.76Y225.70
G1X334.34Y229.73
G1X334.43Y230.13
G1X334.72Y230.29
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndh,node:path,mb:color:#000000,mb:id:pathSlctbcdvndh,mb:clone_of:path654_6_,clip_working_area_clipped:false
G0X333.39Y230.94
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X335.49Y225.02
G1X335.80Y224.69
G1X336.31Y224.50
G1X336.59Y223.73
G1X336.29Y223.22
G1X336.29Y222.76
G1X338.36Y216.91
G1X338.54Y216.79
G1X339.03Y216.97
G1X339.15Y217.04
G1X339.23Y217.46
G1X339.36Y217.63
G1X342.03Y219.42
G1X342.19Y219.75
G1X340.78Y223.68
G1X340.41Y223.92
G1X337.77Y224.36
G1X337.62Y224.74
G1X339.40Y226.75
G1X339.54Y227.12
G1X339.50Y227.41
G1X338.23Y230.99
G1X338.09Y231.19
G1X337.83Y231.27
G1X334.60Y230.99
G1X334.08Y231.31
G1X333.42Y231.10
G1X333.39Y230.94
M05
G0X337.25Y223.13
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X339.78Y223.42
G1X340.07Y223.39
G1X340.32Y223.24
G1X340.50Y223.01
G1X341.45Y220.31
G1X341.48Y220.03
G1X341.33Y219.68
G1X338.91Y218.30
G1X338.67Y218.26
G1X338.42Y218.37
G1X338.29Y218.58
G1X336.87Y222.60
G1X336.95Y222.99
G1X337.25Y223.13
M05
G0X334.72Y230.29
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X337.18Y230.74
G1X337.47Y230.72
G1X337.72Y230.59
G1X337.89Y230.36
G1X338.85Y227.67
G1X338.88Y227.38
G1X338.74Y227.02
G1X336.37Y225.45
G1X336.14Y225.40
G1X335.90Y225.50
G1X335.76Y225.70
G1X334.34Y229.73
G1X334.43Y230.13
G1X334.72Y230.29
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnfw,node:path,mb:color:#000000,mb:id:pathSlctbcdvnfw,mb:clone_of:wa_myfymy-0,clip_working_area_clipped:false
G0X327.34Y230.41
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.40Y213.29
G1X333.69Y212.88
G1X334.20Y212.61
G1X334.84Y212.64
G1X364.09Y223.00
G1X357.28Y242.22
G1X327.99Y231.85
G1X327.65Y231.64
G1X327.37Y231.24
G1X327.28Y230.86
G1X327.34Y230.41
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnfw,node:path,mb:color:#000000,mb:id:pathSlctbcdvnfw,mb:clone_of:wa_myfymy-0,clip_working_area_clipped:false
G0X327.34Y230.41
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X333.40Y213.29
G1X333.69Y212.88
G1X334.20Y212.61
G1X334.84Y212.64
G1X364.09Y223.00
G1X357.28Y242.22
G1X327.99Y231.85
G1X327.65Y231.64
G1X327.37Y231.24
G1X327.28Y230.86
G1X327.34Y230.41
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndg,node:path,mb:color:#000000,mb:id:pathSlctbcdvndg,mb:clone_of:path3572_7_,clip_working_area_clipped:false
G0X343.31Y226.68
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X343.50Y227.02
G1X343.60Y228.07
G1X343.82Y228.93
G1X343.85Y230.00
G1X343.62Y229.83
G1X343.30Y230.75
G1X343.08Y231.05
G1X342.80Y231.25
G1X342.84Y231.00
G1X342.22Y231.06
G1X341.37Y230.80
G1X341.80Y230.70
G1X342.09Y230.51
G1X342.26Y230.22
G1X342.31Y229.92
G1X342.10Y229.46
G1X341.20Y228.22
G1X341.11Y228.55
G1X341.04Y228.44
G1X341.05Y227.98
G1X341.30Y227.34
G1X341.04Y227.48
G1X340.79Y227.76
G1X340.83Y227.64
G1X341.11Y227.12
G1X341.54Y226.75
G1X342.06Y226.52
G1X342.80Y226.38
G1X342.30Y225.73
G1X342.05Y225.22
G1X341.97Y224.60
G1X342.12Y224.01
G1X342.13Y224.38
G1X342.25Y224.66
G1X342.46Y224.00
G1X342.74Y223.64
G1X342.86Y223.59
G1X342.71Y223.88
G1X342.76Y223.90
G1X344.16Y223.53
G1X344.61Y223.33
G1X344.81Y223.03
G1X344.86Y222.69
G1X344.76Y222.36
G1X344.48Y222.01
G1X345.31Y222.35
G1X345.75Y222.78
G1X345.83Y222.54
G1X345.96Y222.85
G1X345.95Y223.27
G1X345.59Y224.17
G1X345.90Y224.19
G1X345.24Y224.98
G1X344.49Y225.54
G1X343.72Y226.32
G1X343.35Y226.47
G1X343.31Y226.68
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndg,node:path,mb:color:#000000,mb:id:pathSlctbcdvndg,mb:clone_of:path3572_7_,clip_working_area_clipped:false
G0X343.31Y226.68
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X343.50Y227.02
G1X343.60Y228.07
G1X343.82Y228.93
G1X343.85Y230.00
G1X343.62Y229.83
G1X343.30Y230.75
G1X343.08Y231.05
G1X342.80Y231.25
G1X342.84Y231.00
G1X342.22Y231.06
G1X341.37Y230.80
G1X341.80Y230.70
G1X342.09Y230.51
G1X342.26Y230.22
G1X342.31Y229.92
G1X342.10Y229.46
G1X341.20Y228.22
G1X341.11Y228.55
G1X341.04Y228.44
G1X341.05Y227.98
G1X341.30Y227.34
G1X341.04Y227.48
G1X340.79Y227.76
G1X340.83Y227.64
G1X341.11Y227.12
G1X341.54Y226.75
G1X342.06Y226.52
G1X342.80Y226.38
G1X342.30Y225.73
G1X342.05Y225.22
G1X341.97Y224.60
G1X342.12Y224.01
G1X342.13Y224.38
G1X342.25Y224.66
G1X342.46Y224.00
G1X342.74Y223.64
G1X342.86Y223.59
G1X342.71Y223.88
G1X342.76Y223.90
G1X344.16Y223.53
G1X344.61Y223.33
G1X344.81Y223.03
G1X344.86Y222.69
G1X344.76Y222.36
G1X344.48Y222.01
G1X345.31Y222.35
G1X345.75Y222.78
G1X345.83Y222.54
G1X345.96Y222.85
G1X345.95Y223.27
G1X345.59Y224.17
G1X345.90Y224.19
G1X345.24Y224.98
G1X344.49Y225.54
G1X343.72Y226.32
G1X343.35Y226.47
G1X343.31Y226.68
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndk,node:path,mb:color:#000000,mb:id:pathSlctbcdvndk,mb:clone_of:wa_luroti-0,clip_working_area_clipped:false
G0X349.57Y217.86
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X349.89Y216.97
G1X348.52Y216.48
G1X348.99Y215.18
G1X353.22Y216.68
G1X352.76Y217.99
G1X351.40Y217.50
G1X351.08Y218.39
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndk,node:path,mb:color:#000000,mb:id:pathSlctbcdvndk,mb:clone_of:wa_luroti-0,clip_working_area_clipped:false
G0X349.57Y217.86
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X349.89Y216.97
G1X348.52Y216.48
G1X348.99Y215.18
G1X353.22Y216.68
G1X352.76Y217.99
G1X351.40Y217.50
G1X351.08Y218.39
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndi,node:path,mb:color:#000000,mb:id:pathSlctbcdvndi,mb:clone_of:polygon656_6_,clip_working_area_clipped:false
G0X356.41Y215.97
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X352.27Y214.50
G1X352.53Y213.76
G1X356.67Y215.22
G1X356.10Y214.02
G1X357.17Y214.40
G1X357.98Y216.10
G1X356.28Y216.92
G1X355.21Y216.54
G1X356.41Y215.97
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndi,node:path,mb:color:#000000,mb:id:pathSlctbcdvndi,mb:clone_of:polygon656_6_,clip_working_area_clipped:false
G0X356.41Y215.97
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X352.27Y214.50
G1X352.53Y213.76
G1X356.67Y215.22
G1X356.10Y214.02
G1X357.17Y214.40
G1X357.98Y216.10
G1X356.28Y216.92
G1X355.21Y216.54
G1X356.41Y215.97
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndj,node:path,mb:color:#000000,mb:id:pathSlctbcdvndj,mb:clone_of:polygon658_6_,clip_working_area_clipped:false
G0X346.52Y213.46
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X345.70Y211.76
G1X347.41Y210.94
G1X348.48Y211.32
G1X347.28Y211.89
G1X351.42Y213.36
G1X351.15Y214.10
G1X347.01Y212.64
G1X347.59Y213.84
G1X346.52Y213.46
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndj,node:path,mb:color:#000000,mb:id:pathSlctbcdvndj,mb:clone_of:polygon658_6_,clip_working_area_clipped:false
G0X346.52Y213.46
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X345.70Y211.76
G1X347.41Y210.94
G1X348.48Y211.32
G1X347.28Y211.89
G1X351.42Y213.36
G1X351.15Y214.10
G1X347.01Y212.64
G1X347.59Y213.84
G1X346.52Y213.46
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnfx,node:path,mb:color:#000000,mb:id:pathSlctbcdvnfx,mb:clone_of:wa_roteze-0,clip_working_area_clipped:false
G0X336.73Y213.31
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.92Y232.54
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnfx,node:path,mb:color:#000000,mb:id:pathSlctbcdvnfx,mb:clone_of:wa_roteze-0,clip_working_area_clipped:false
G0X336.73Y213.31
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X329.92Y232.54
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd6,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd6,mb:clone_of:path627_6_,clip_working_area_clipped:false
G0X344.41Y245.93
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X344.92Y245.99
G1X345.34Y245.84
G1X345.66Y245.51
G1X345.88Y245.04
G1X345.97Y244.50
G1X345.86Y244.08
G1X345.59Y243.74
G1X345.20Y243.54
G1X344.78Y243.49
G1X344.37Y243.61
G1X344.58Y244.04
G1X345.01Y243.95
G1X345.23Y244.04
G1X345.42Y244.25
G1X345.46Y244.72
G1X345.18Y245.35
G1X344.80Y245.55
G1X344.43Y245.45
G1X344.19Y245.14
G1X343.76Y245.33
G1X344.04Y245.72
G1X344.41Y245.93
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd6,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd6,mb:clone_of:path627_6_,clip_working_area_clipped:false
G0X344.41Y245.93
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X344.92Y245.99
G1X345.34Y245.84
G1X345.66Y245.51
G1X345.88Y245.04
G1X345.97Y244.50
G1X345.86Y244.08
G1X345.59Y243.74
G1X345.20Y243.54
G1X344.78Y243.49
G1X344.37Y243.61
G1X344.58Y244.04
G1X345.01Y243.95
G1X345.23Y244.04
G1X345.42Y244.25
G1X345.46Y244.72
G1X345.18Y245.35
G1X344.80Y245.55
G1X344.43Y245.45
G1X344.19Y245.14
G1X343.76Y245.33
G1X344.04Y245.72
G1X344.41Y245.93
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd5,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd5,mb:clone_of:path625_6_,clip_working_area_clipped:false
G0X346.32Y246.30
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X346.59Y246.64
G1X347.03Y246.85
G1X347.47Y246.87
G1X347.86Y246.69
G1X348.18Y246.28
G1X348.41Y245.61
G1X348.41Y245.14
G1X348.22Y244.75
G1X347.91Y244.52
G1X347.49Y244.39
G1X347.08Y244.43
G1X346.78Y244.61
G1X346.50Y244.98
G1X346.30Y245.50
G1X346.24Y245.94
G1X346.32Y246.30
M05
G0X347.22Y244.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X347.41Y244.83
G1X347.71Y244.91
G1X347.85Y245.03
G1X347.94Y245.28
G1X347.89Y245.66
G1X347.70Y246.13
G1X347.53Y246.34
G1X347.27Y246.43
G1X346.91Y246.31
G1X346.73Y245.94
G1X346.94Y245.21
G1X347.22Y244.88
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd5,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd5,mb:clone_of:path625_6_,clip_working_area_clipped:false
G0X346.32Y246.30
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X346.59Y246.64
G1X347.03Y246.85
G1X347.47Y246.87
G1X347.86Y246.69
G1X348.18Y246.28
G1X348.41Y245.61
G1X348.41Y245.14
G1X348.22Y244.75
G1X347.91Y244.52
G1X347.49Y244.39
G1X347.08Y244.43
G1X346.78Y244.61
G1X346.50Y244.98
G1X346.30Y245.50
G1X346.24Y245.94
G1X346.32Y246.30
M05
G0X347.22Y244.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X347.41Y244.83
G1X347.71Y244.91
G1X347.85Y245.03
G1X347.94Y245.28
G1X347.89Y245.66
G1X347.70Y246.13
G1X347.53Y246.34
G1X347.27Y246.43
G1X346.91Y246.31
G1X346.73Y245.94
G1X346.94Y245.21
G1X347.22Y244.88
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd4,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd4,mb:clone_of:path623_6_,clip_working_area_clipped:false
G0X349.37Y245.45
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X348.67Y247.41
G1X349.14Y247.57
G1X349.83Y245.61
G1X350.10Y245.71
G1X350.22Y245.35
G1X349.96Y245.26
G1X350.11Y244.76
G1X350.01Y244.32
G1X349.77Y244.12
G1X349.37Y243.97
G1X349.23Y244.37
G1X349.59Y244.56
G1X349.60Y244.80
G1X349.49Y245.09
G1X349.03Y244.93
G1X348.91Y245.29
G1X349.37Y245.45
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd4,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd4,mb:clone_of:path623_6_,clip_working_area_clipped:false
G0X349.37Y245.45
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X348.67Y247.41
G1X349.14Y247.57
G1X349.83Y245.61
G1X350.10Y245.71
G1X350.22Y245.35
G1X349.96Y245.26
G1X350.11Y244.76
G1X350.01Y244.32
G1X349.77Y244.12
G1X349.37Y243.97
G1X349.23Y244.37
G1X349.59Y244.56
G1X349.60Y244.80
G1X349.49Y245.09
G1X349.03Y244.93
G1X348.91Y245.29
G1X349.37Y245.45
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndl,node:path,mb:color:#000000,mb:id:pathSlctbcdvndl,mb:clone_of:polygon668_2_,clip_working_area_clipped:false
G0X362.81Y226.59
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X361.18Y225.26
G1X360.71Y226.60
G1X362.81Y226.59
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndl,node:path,mb:color:#000000,mb:id:pathSlctbcdvndl,mb:clone_of:polygon668_2_,clip_working_area_clipped:false
G0X362.81Y226.59
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X361.18Y225.26
G1X360.71Y226.60
G1X362.81Y226.59
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncs,node:path,mb:color:#000000,mb:id:pathSlctbcdvncs,mb:clone_of:path595_6_,clip_working_area_clipped:false
G0X369.82Y204.66
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X369.59Y204.58
G1X369.88Y204.40
G1X370.02Y204.16
G1X370.09Y203.82
G1X370.01Y203.48
G1X369.60Y203.12
G1X368.87Y202.86
G1X368.41Y202.83
G1X368.02Y203.06
G1X367.81Y203.57
G1X367.91Y203.98
G1X366.84Y203.60
G1X366.69Y204.02
G1X369.67Y205.08
G1X369.82Y204.66
M05
G0X368.21Y203.59
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X368.31Y203.41
G1X368.53Y203.30
G1X369.07Y203.39
G1X369.58Y203.69
G1X369.65Y203.84
G1X369.62Y204.09
G1X369.52Y204.26
G1X369.30Y204.37
G1X368.76Y204.27
G1X368.25Y203.98
G1X368.18Y203.83
G1X368.21Y203.59
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncs,node:path,mb:color:#000000,mb:id:pathSlctbcdvncs,mb:clone_of:path595_6_,clip_working_area_clipped:false
G0X369.82Y204.66
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X369.59Y204.58
G1X369.88Y204.40
G1X370.02Y204.16
G1X370.09Y203.82
G1X370.01Y203.48
G1X369.60Y203.12
G1X368.87Y202.86
G1X368.41Y202.83
G1X368.02Y203.06
G1X367.81Y203.57
G1X367.91Y203.98
G1X366.84Y203.60
G1X366.69Y204.02
G1X369.67Y205.08
G1X369.82Y204.66
M05
G0X368.21Y203.59
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X368.31Y203.41
G1X368.53Y203.30
G1X369.07Y203.39
G1X369.58Y203.69
G1X369.65Y203.84
G1X369.62Y204.09
G1X369.52Y204.26
G1X369.30Y204.37
G1X368.76Y204.27
G1X368.25Y203.98
G1X368.18Y203.83
G1X368.21Y203.59
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncr,node:path,mb:color:#000000,mb:id:pathSlctbcdvncr,mb:clone_of:path593_6_,clip_working_area_clipped:false
G0X370.63Y202.37
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X370.44Y202.30
G1X370.77Y202.00
G1X370.92Y201.50
G1X370.89Y201.25
G1X370.76Y201.02
G1X370.37Y200.82
G1X369.94Y200.88
G1X369.67Y201.19
G1X369.40Y201.92
G1X369.05Y201.75
G1X368.96Y201.53
G1X369.10Y201.08
G1X369.39Y200.87
G1X369.22Y200.50
G1X368.88Y200.72
G1X368.68Y201.04
G1X368.56Y201.50
G1X368.57Y201.79
G1X368.73Y202.09
G1X369.01Y202.26
G1X370.48Y202.79
G1X370.63Y202.37
M05
G0X369.69Y202.03
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X369.98Y201.33
G1X370.22Y201.23
G1X370.45Y201.35
G1X370.50Y201.64
G1X370.33Y202.02
G1X370.06Y202.13
G1X369.69Y202.03
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncr,node:path,mb:color:#000000,mb:id:pathSlctbcdvncr,mb:clone_of:path593_6_,clip_working_area_clipped:false
G0X370.63Y202.37
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X370.44Y202.30
G1X370.77Y202.00
G1X370.92Y201.50
G1X370.89Y201.25
G1X370.76Y201.02
G1X370.37Y200.82
G1X369.94Y200.88
G1X369.67Y201.19
G1X369.40Y201.92
G1X369.05Y201.75
G1X368.96Y201.53
G1X369.10Y201.08
G1X369.39Y200.87
G1X369.22Y200.50
G1X368.88Y200.72
G1X368.68Y201.04
G1X368.56Y201.50
G1X368.57Y201.79
G1X368.73Y202.09
G1X369.01Y202.26
G1X370.48Y202.79
G1X370.63Y202.37
M05
G0X369.69Y202.03
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X369.98Y201.33
G1X370.22Y201.23
G1X370.45Y201.35
G1X370.50Y201.64
G1X370.33Y202.02
G1X370.06Y202.13
G1X369.69Y202.03
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncq,node:path,mb:color:#000000,mb:id:pathSlctbcdvncq,mb:clone_of:path591_6_,clip_working_area_clipped:false
G0X370.78Y198.95
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X371.06Y199.10
G1X371.20Y199.32
G1X371.14Y199.80
G1X370.79Y200.14
G1X370.95Y200.50
G1X371.16Y200.38
G1X371.54Y199.88
G1X371.62Y199.56
G1X371.61Y199.22
G1X371.33Y198.77
G1X370.75Y198.46
G1X370.10Y198.40
G1X369.62Y198.64
G1X369.35Y199.20
G1X369.35Y199.49
G1X369.49Y199.82
G1X369.81Y200.12
G1X370.30Y200.33
G1X370.78Y198.95
M05
G0X369.88Y199.64
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X369.73Y199.32
G1X369.86Y198.95
G1X370.09Y198.81
G1X370.49Y198.84
G1X370.15Y199.80
G1X369.88Y199.64
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncq,node:path,mb:color:#000000,mb:id:pathSlctbcdvncq,mb:clone_of:path591_6_,clip_working_area_clipped:false
G0X370.78Y198.95
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X371.06Y199.10
G1X371.20Y199.32
G1X371.14Y199.80
G1X370.79Y200.14
G1X370.95Y200.50
G1X371.16Y200.38
G1X371.54Y199.88
G1X371.62Y199.56
G1X371.61Y199.22
G1X371.33Y198.77
G1X370.75Y198.46
G1X370.10Y198.40
G1X369.62Y198.64
G1X369.35Y199.20
G1X369.35Y199.49
G1X369.49Y199.82
G1X369.81Y200.12
G1X370.30Y200.33
G1X370.78Y198.95
M05
G0X369.88Y199.64
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X369.73Y199.32
G1X369.86Y198.95
G1X370.09Y198.81
G1X370.49Y198.84
G1X370.15Y199.80
G1X369.88Y199.64
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncp,node:path,mb:color:#000000,mb:id:pathSlctbcdvncp,mb:clone_of:path589_6_,clip_working_area_clipped:false
G0X372.22Y197.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X370.76Y197.35
G1X370.58Y197.09
G1X370.60Y196.83
G1X370.75Y196.61
G1X371.06Y196.52
G1X372.52Y197.02
G1X372.67Y196.59
G1X369.69Y195.54
G1X369.54Y195.96
G1X370.61Y196.34
G1X370.32Y196.56
G1X370.15Y196.91
G1X370.14Y197.28
G1X370.32Y197.61
G1X370.66Y197.81
G1X372.06Y198.31
G1X372.22Y197.88
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncp,node:path,mb:color:#000000,mb:id:pathSlctbcdvncp,mb:clone_of:path589_6_,clip_working_area_clipped:false
G0X372.22Y197.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X370.76Y197.35
G1X370.58Y197.09
G1X370.60Y196.83
G1X370.75Y196.61
G1X371.06Y196.52
G1X372.52Y197.02
G1X372.67Y196.59
G1X369.69Y195.54
G1X369.54Y195.96
G1X370.61Y196.34
G1X370.32Y196.56
G1X370.15Y196.91
G1X370.14Y197.28
G1X370.32Y197.61
G1X370.66Y197.81
G1X372.06Y198.31
G1X372.22Y197.88
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnco,node:path,mb:color:#000000,mb:id:pathSlctbcdvnco,mb:clone_of:path587_6_,clip_working_area_clipped:false
G0X371.29Y195.35
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X371.26Y194.98
G1X371.41Y194.77
G1X371.58Y194.70
G1X371.83Y194.71
G1X373.17Y195.18
G1X373.32Y194.76
G1X371.20Y194.00
G1X371.05Y194.42
G1X371.28Y194.50
G1X370.92Y194.79
G1X370.78Y195.27
G1X370.85Y195.56
G1X371.29Y195.35
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnco,node:path,mb:color:#000000,mb:id:pathSlctbcdvnco,mb:clone_of:path587_6_,clip_working_area_clipped:false
G0X371.29Y195.35
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X371.26Y194.98
G1X371.41Y194.77
G1X371.58Y194.70
G1X371.83Y194.71
G1X373.17Y195.18
G1X373.32Y194.76
G1X371.20Y194.00
G1X371.05Y194.42
G1X371.28Y194.50
G1X370.92Y194.79
G1X370.78Y195.27
G1X370.85Y195.56
G1X371.29Y195.35
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncn,node:path,mb:color:#000000,mb:id:pathSlctbcdvncn,mb:clone_of:path585_6_,clip_working_area_clipped:false
G0X373.07Y192.48
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X373.35Y192.63
G1X373.49Y192.85
G1X373.44Y193.33
G1X373.08Y193.67
G1X373.24Y194.03
G1X373.45Y193.91
G1X373.83Y193.41
G1X373.91Y193.09
G1X373.90Y192.75
G1X373.62Y192.30
G1X373.04Y191.99
G1X372.39Y191.93
G1X371.91Y192.17
G1X371.64Y192.73
G1X371.64Y193.02
G1X371.78Y193.35
G1X372.10Y193.65
G1X372.59Y193.86
G1X373.07Y192.48
M05
G0X372.17Y193.17
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X372.02Y192.85
G1X372.15Y192.48
G1X372.38Y192.34
G1X372.78Y192.38
G1X372.44Y193.33
G1X372.17Y193.17
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncn,node:path,mb:color:#000000,mb:id:pathSlctbcdvncn,mb:clone_of:path585_6_,clip_working_area_clipped:false
G0X373.07Y192.48
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X373.35Y192.63
G1X373.49Y192.85
G1X373.44Y193.33
G1X373.08Y193.67
G1X373.24Y194.03
G1X373.45Y193.91
G1X373.83Y193.41
G1X373.91Y193.09
G1X373.90Y192.75
G1X373.62Y192.30
G1X373.04Y191.99
G1X372.39Y191.93
G1X371.91Y192.17
G1X371.64Y192.73
G1X371.64Y193.02
G1X371.78Y193.35
G1X372.10Y193.65
G1X372.59Y193.86
G1X373.07Y192.48
M05
G0X372.17Y193.17
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X372.02Y192.85
G1X372.15Y192.48
G1X372.38Y192.34
G1X372.78Y192.38
G1X372.44Y193.33
G1X372.17Y193.17
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncm,node:path,mb:color:#000000,mb:id:pathSlctbcdvncm,mb:clone_of:path583_6_,clip_working_area_clipped:false
G0X374.64Y191.11
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X374.75Y190.53
G1X374.65Y190.11
G1X374.27Y190.29
G1X374.35Y190.57
G1X374.32Y190.85
G1X374.18Y191.18
G1X373.98Y191.34
G1X373.75Y191.30
G1X373.66Y191.17
G1X373.80Y190.24
G1X373.71Y190.00
G1X373.50Y189.82
G1X373.20Y189.74
G1X372.85Y189.83
G1X372.58Y190.11
G1X372.42Y190.51
G1X372.41Y191.18
G1X372.79Y191.05
G1X372.77Y190.67
G1X372.93Y190.27
G1X373.07Y190.18
G1X373.31Y190.22
G1X373.39Y190.45
G1X373.26Y191.05
G1X373.28Y191.39
G1X373.41Y191.61
G1X373.71Y191.77
G1X373.98Y191.79
G1X374.23Y191.69
G1X374.47Y191.45
G1X374.64Y191.11
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncm,node:path,mb:color:#000000,mb:id:pathSlctbcdvncm,mb:clone_of:path583_6_,clip_working_area_clipped:false
G0X374.64Y191.11
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X374.75Y190.53
G1X374.65Y190.11
G1X374.27Y190.29
G1X374.35Y190.57
G1X374.32Y190.85
G1X374.18Y191.18
G1X373.98Y191.34
G1X373.75Y191.30
G1X373.66Y191.17
G1X373.80Y190.24
G1X373.71Y190.00
G1X373.50Y189.82
G1X373.20Y189.74
G1X372.85Y189.83
G1X372.58Y190.11
G1X372.42Y190.51
G1X372.41Y191.18
G1X372.79Y191.05
G1X372.77Y190.67
G1X372.93Y190.27
G1X373.07Y190.18
G1X373.31Y190.22
G1X373.39Y190.45
G1X373.26Y191.05
G1X373.28Y191.39
G1X373.41Y191.61
G1X373.71Y191.77
G1X373.98Y191.79
G1X374.23Y191.69
G1X374.47Y191.45
G1X374.64Y191.11
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncl,node:path,mb:color:#000000,mb:id:pathSlctbcdvncl,mb:clone_of:path581_6_,clip_working_area_clipped:false
G0X375.24Y189.34
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.05Y189.27
G1X375.38Y188.97
G1X375.54Y188.47
G1X375.51Y188.22
G1X375.37Y187.99
G1X374.99Y187.79
G1X374.56Y187.85
G1X374.28Y188.16
G1X374.01Y188.89
G1X373.66Y188.72
G1X373.57Y188.50
G1X373.72Y188.05
G1X374.00Y187.84
G1X373.84Y187.47
G1X373.49Y187.69
G1X373.30Y188.01
G1X373.17Y188.47
G1X373.19Y188.76
G1X373.35Y189.06
G1X373.63Y189.23
G1X375.09Y189.75
G1X375.24Y189.34
M05
G0X374.31Y189.00
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X374.59Y188.30
G1X374.83Y188.20
G1X375.07Y188.32
G1X375.12Y188.61
G1X374.95Y188.99
G1X374.68Y189.10
G1X374.31Y189.00
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncl,node:path,mb:color:#000000,mb:id:pathSlctbcdvncl,mb:clone_of:path581_6_,clip_working_area_clipped:false
G0X375.24Y189.34
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.05Y189.27
G1X375.38Y188.97
G1X375.54Y188.47
G1X375.51Y188.22
G1X375.37Y187.99
G1X374.99Y187.79
G1X374.56Y187.85
G1X374.28Y188.16
G1X374.01Y188.89
G1X373.66Y188.72
G1X373.57Y188.50
G1X373.72Y188.05
G1X374.00Y187.84
G1X373.84Y187.47
G1X373.49Y187.69
G1X373.30Y188.01
G1X373.17Y188.47
G1X373.19Y188.76
G1X373.35Y189.06
G1X373.63Y189.23
G1X375.09Y189.75
G1X375.24Y189.34
M05
G0X374.31Y189.00
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X374.59Y188.30
G1X374.83Y188.20
G1X375.07Y188.32
G1X375.12Y188.61
G1X374.95Y188.99
G1X374.68Y189.10
G1X374.31Y189.00
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnck,node:path,mb:color:#000000,mb:id:pathSlctbcdvnck,mb:clone_of:path579_6_,clip_working_area_clipped:false
G0X375.91Y187.46
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.91Y187.00
G1X375.66Y186.73
G1X373.13Y185.83
G1X372.98Y186.25
G1X375.40Y187.11
G1X375.54Y187.31
G1X375.45Y187.60
G1X375.81Y187.73
G1X375.91Y187.46
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnck,node:path,mb:color:#000000,mb:id:pathSlctbcdvnck,mb:clone_of:path579_6_,clip_working_area_clipped:false
G0X375.91Y187.46
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.91Y187.00
G1X375.66Y186.73
G1X373.13Y185.83
G1X372.98Y186.25
G1X375.40Y187.11
G1X375.54Y187.31
G1X375.45Y187.60
G1X375.81Y187.73
G1X375.91Y187.46
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnde,node:path,mb:color:#000000,mb:id:pathSlctbcdvnde,mb:clone_of:polygon643_6_,clip_working_area_clipped:false
G0X373.80Y182.99
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X373.09Y181.51
G1X374.58Y180.80
G1X375.51Y181.13
G1X374.46Y181.63
G1X378.06Y182.90
G1X377.83Y183.55
G1X374.23Y182.27
G1X374.73Y183.32
G1X373.80Y182.99
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnde,node:path,mb:color:#000000,mb:id:pathSlctbcdvnde,mb:clone_of:polygon643_6_,clip_working_area_clipped:false
G0X373.80Y182.99
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X373.09Y181.51
G1X374.58Y180.80
G1X375.51Y181.13
G1X374.46Y181.63
G1X378.06Y182.90
G1X377.83Y183.55
G1X374.23Y182.27
G1X374.73Y183.32
G1X373.80Y182.99
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvndd,node:path,mb:color:#000000,mb:id:pathSlctbcdvndd,mb:clone_of:polygon641_6_,clip_working_area_clipped:false
G0X381.99Y185.02
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X378.38Y183.75
G1X378.61Y183.10
G1X382.22Y184.37
G1X381.72Y183.33
G1X382.65Y183.66
G1X383.36Y185.14
G1X381.87Y185.85
G1X380.94Y185.52
G1X381.99Y185.02
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvndd,node:path,mb:color:#000000,mb:id:pathSlctbcdvndd,mb:clone_of:polygon641_6_,clip_working_area_clipped:false
G0X381.99Y185.02
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X378.38Y183.75
G1X378.61Y183.10
G1X382.22Y184.37
G1X381.72Y183.33
G1X382.65Y183.66
G1X383.36Y185.14
G1X381.87Y185.85
G1X380.94Y185.52
G1X381.99Y185.02
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncu,node:path,mb:color:#000000,mb:id:pathSlctbcdvncu,mb:clone_of:path599_6_,clip_working_area_clipped:false
G0X380.39Y191.32
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X378.94Y190.78
G1X378.75Y190.53
G1X378.77Y190.27
G1X378.99Y190.00
G1X379.27Y189.96
G1X380.70Y190.45
G1X380.85Y190.03
G1X379.39Y189.49
G1X379.21Y189.24
G1X379.23Y188.97
G1X379.38Y188.75
G1X379.69Y188.66
G1X381.15Y189.16
G1X381.30Y188.73
G1X379.18Y187.98
G1X379.03Y188.40
G1X379.25Y188.48
G1X378.95Y188.70
G1X378.76Y189.15
G1X378.78Y189.42
G1X378.91Y189.67
G1X378.62Y189.83
G1X378.40Y190.13
G1X378.31Y190.42
G1X378.35Y190.79
G1X378.47Y191.00
G1X378.74Y191.20
G1X380.24Y191.75
G1X380.39Y191.32
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncu,node:path,mb:color:#000000,mb:id:pathSlctbcdvncu,mb:clone_of:path599_6_,clip_working_area_clipped:false
G0X380.39Y191.32
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X378.94Y190.78
G1X378.75Y190.53
G1X378.77Y190.27
G1X378.99Y190.00
G1X379.27Y189.96
G1X380.70Y190.45
G1X380.85Y190.03
G1X379.39Y189.49
G1X379.21Y189.24
G1X379.23Y188.97
G1X379.38Y188.75
G1X379.69Y188.66
G1X381.15Y189.16
G1X381.30Y188.73
G1X379.18Y187.98
G1X379.03Y188.40
G1X379.25Y188.48
G1X378.95Y188.70
G1X378.76Y189.15
G1X378.78Y189.42
G1X378.91Y189.67
G1X378.62Y189.83
G1X378.40Y190.13
G1X378.31Y190.42
G1X378.35Y190.79
G1X378.47Y191.00
G1X378.74Y191.20
G1X380.24Y191.75
G1X380.39Y191.32
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncv,node:path,mb:color:#000000,mb:id:pathSlctbcdvncv,mb:clone_of:path601_6_,clip_working_area_clipped:false
G0X379.60Y193.54
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X379.41Y193.48
G1X379.74Y193.18
G1X379.89Y192.68
G1X379.87Y192.43
G1X379.73Y192.20
G1X379.34Y192.00
G1X378.91Y192.06
G1X378.64Y192.37
G1X378.37Y193.10
G1X378.02Y192.93
G1X377.93Y192.71
G1X378.07Y192.25
G1X378.36Y192.05
G1X378.19Y191.68
G1X377.85Y191.90
G1X377.66Y192.22
G1X377.53Y192.68
G1X377.54Y192.97
G1X377.71Y193.27
G1X377.98Y193.44
G1X379.45Y193.96
G1X379.60Y193.54
M05
G0X378.67Y193.20
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X378.95Y192.51
G1X379.19Y192.41
G1X379.43Y192.52
G1X379.48Y192.82
G1X379.30Y193.20
G1X379.03Y193.31
G1X378.67Y193.20
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncv,node:path,mb:color:#000000,mb:id:pathSlctbcdvncv,mb:clone_of:path601_6_,clip_working_area_clipped:false
G0X379.60Y193.54
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X379.41Y193.48
G1X379.74Y193.18
G1X379.89Y192.68
G1X379.87Y192.43
G1X379.73Y192.20
G1X379.34Y192.00
G1X378.91Y192.06
G1X378.64Y192.37
G1X378.37Y193.10
G1X378.02Y192.93
G1X377.93Y192.71
G1X378.07Y192.25
G1X378.36Y192.05
G1X378.19Y191.68
G1X377.85Y191.90
G1X377.66Y192.22
G1X377.53Y192.68
G1X377.54Y192.97
G1X377.71Y193.27
G1X377.98Y193.44
G1X379.45Y193.96
G1X379.60Y193.54
M05
G0X378.67Y193.20
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X378.95Y192.51
G1X379.19Y192.41
G1X379.43Y192.52
G1X379.48Y192.82
G1X379.30Y193.20
G1X379.03Y193.31
G1X378.67Y193.20
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncw,node:path,mb:color:#000000,mb:id:pathSlctbcdvncw,mb:clone_of:path603_6_,clip_working_area_clipped:false
G0X379.00Y195.25
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X379.02Y194.88
G1X378.74Y194.52
G1X377.41Y194.03
G1X377.49Y193.79
G1X377.17Y193.68
G1X377.08Y193.92
G1X376.47Y193.70
G1X376.32Y194.13
G1X376.93Y194.35
G1X376.78Y194.76
G1X377.11Y194.87
G1X377.26Y194.46
G1X378.56Y194.95
G1X378.62Y195.10
G1X378.54Y195.38
G1X378.91Y195.51
G1X379.00Y195.25
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncw,node:path,mb:color:#000000,mb:id:pathSlctbcdvncw,mb:clone_of:path603_6_,clip_working_area_clipped:false
G0X379.00Y195.25
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X379.02Y194.88
G1X378.74Y194.52
G1X377.41Y194.03
G1X377.49Y193.79
G1X377.17Y193.68
G1X377.08Y193.92
G1X376.47Y193.70
G1X376.32Y194.13
G1X376.93Y194.35
G1X376.78Y194.76
G1X377.11Y194.87
G1X377.26Y194.46
G1X378.56Y194.95
G1X378.62Y195.10
G1X378.54Y195.38
G1X378.91Y195.51
G1X379.00Y195.25
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncx,node:path,mb:color:#000000,mb:id:pathSlctbcdvncx,mb:clone_of:path605_6_,clip_working_area_clipped:false
G0X377.67Y196.01
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X377.94Y196.17
G1X378.09Y196.38
G1X378.03Y196.86
G1X377.67Y197.20
G1X377.83Y197.56
G1X378.04Y197.44
G1X378.42Y196.94
G1X378.51Y196.62
G1X378.50Y196.28
G1X378.22Y195.83
G1X377.64Y195.53
G1X376.99Y195.46
G1X376.51Y195.70
G1X376.24Y196.26
G1X376.24Y196.55
G1X376.38Y196.88
G1X376.70Y197.18
G1X377.18Y197.39
G1X377.67Y196.01
M05
G0X376.77Y196.70
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X376.62Y196.38
G1X376.75Y196.01
G1X376.98Y195.87
G1X377.37Y195.91
G1X377.04Y196.86
G1X376.77Y196.70
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncx,node:path,mb:color:#000000,mb:id:pathSlctbcdvncx,mb:clone_of:path605_6_,clip_working_area_clipped:false
G0X377.67Y196.01
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X377.94Y196.17
G1X378.09Y196.38
G1X378.03Y196.86
G1X377.67Y197.20
G1X377.83Y197.56
G1X378.04Y197.44
G1X378.42Y196.94
G1X378.51Y196.62
G1X378.50Y196.28
G1X378.22Y195.83
G1X377.64Y195.53
G1X376.99Y195.46
G1X376.51Y195.70
G1X376.24Y196.26
G1X376.24Y196.55
G1X376.38Y196.88
G1X376.70Y197.18
G1X377.18Y197.39
G1X377.67Y196.01
M05
G0X376.77Y196.70
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X376.62Y196.38
G1X376.75Y196.01
G1X376.98Y195.87
G1X377.37Y195.91
G1X377.04Y196.86
G1X376.77Y196.70
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncy,node:path,mb:color:#000000,mb:id:pathSlctbcdvncy,mb:clone_of:path607_6_,clip_working_area_clipped:false
G0X375.88Y198.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.86Y198.51
G1X376.01Y198.30
G1X376.18Y198.23
G1X376.43Y198.24
G1X377.77Y198.71
G1X377.92Y198.29
G1X375.80Y197.53
G1X375.65Y197.95
G1X375.88Y198.03
G1X375.52Y198.32
G1X375.38Y198.80
G1X375.45Y199.09
G1X375.88Y198.88
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncy,node:path,mb:color:#000000,mb:id:pathSlctbcdvncy,mb:clone_of:path607_6_,clip_working_area_clipped:false
G0X375.88Y198.88
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.86Y198.51
G1X376.01Y198.30
G1X376.18Y198.23
G1X376.43Y198.24
G1X377.77Y198.71
G1X377.92Y198.29
G1X375.80Y197.53
G1X375.65Y197.95
G1X375.88Y198.03
G1X375.52Y198.32
G1X375.38Y198.80
G1X375.45Y199.09
G1X375.88Y198.88
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvncz,node:path,mb:color:#000000,mb:id:pathSlctbcdvncz,mb:clone_of:path609_6_,clip_working_area_clipped:false
G0X374.74Y199.21
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X374.28Y199.05
G1X374.12Y199.50
G1X374.58Y199.66
G1X374.74Y199.21
M05
G0X377.27Y200.12
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.15Y199.37
G1X375.00Y199.80
G1X377.12Y200.55
G1X377.27Y200.12
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvncz,node:path,mb:color:#000000,mb:id:pathSlctbcdvncz,mb:clone_of:path609_6_,clip_working_area_clipped:false
G0X374.74Y199.21
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X374.28Y199.05
G1X374.12Y199.50
G1X374.58Y199.66
G1X374.74Y199.21
M05
G0X377.27Y200.12
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.15Y199.37
G1X375.00Y199.80
G1X377.12Y200.55
G1X377.27Y200.12
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd0,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd0,mb:clone_of:path611_6_,clip_working_area_clipped:false
G0X376.48Y202.37
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X376.28Y202.30
G1X376.61Y202.01
G1X376.77Y201.51
G1X376.74Y201.25
G1X376.60Y201.03
G1X376.22Y200.82
G1X375.79Y200.89
G1X375.52Y201.19
G1X375.24Y201.92
G1X374.89Y201.75
G1X374.81Y201.53
G1X374.95Y201.08
G1X375.23Y200.88
G1X375.07Y200.51
G1X374.73Y200.72
G1X374.53Y201.05
G1X374.41Y201.50
G1X374.42Y201.79
G1X374.58Y202.09
G1X374.86Y202.27
G1X376.33Y202.79
G1X376.48Y202.37
M05
G0X375.54Y202.03
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.83Y201.34
G1X376.06Y201.24
G1X376.30Y201.35
G1X376.35Y201.65
G1X376.18Y202.02
G1X375.91Y202.14
G1X375.54Y202.03
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd0,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd0,mb:clone_of:path611_6_,clip_working_area_clipped:false
G0X376.48Y202.37
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X376.28Y202.30
G1X376.61Y202.01
G1X376.77Y201.51
G1X376.74Y201.25
G1X376.60Y201.03
G1X376.22Y200.82
G1X375.79Y200.89
G1X375.52Y201.19
G1X375.24Y201.92
G1X374.89Y201.75
G1X374.81Y201.53
G1X374.95Y201.08
G1X375.23Y200.88
G1X375.07Y200.51
G1X374.73Y200.72
G1X374.53Y201.05
G1X374.41Y201.50
G1X374.42Y201.79
G1X374.58Y202.09
G1X374.86Y202.27
G1X376.33Y202.79
G1X376.48Y202.37
M05
G0X375.54Y202.03
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.83Y201.34
G1X376.06Y201.24
G1X376.30Y201.35
G1X376.35Y201.65
G1X376.18Y202.02
G1X375.91Y202.14
G1X375.54Y202.03
M05

; Layer:compSvg, outline of:pathSlctbcdvnnc, stroke:#000000, {u'passes': 2, u'feedrate': 200, u'progressive': False, u'color': u'#000000', u'intensity': 1300, u'intensity_user': 100, u'cut_compressor': 100, 'mpr': 13.0, 'svgDPI': 90, u'engrave': False, u'pierce_time': 0, 'laserhead_model_id': None}
; pass:1/2
;_gc_nextgen_svg_id:pathSlctbcdvnd1,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd1,mb:clone_of:path613_6_,clip_working_area_clipped:false
G0X375.89Y204.01
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.90Y203.55
G1X375.65Y203.29
G1X373.12Y202.38
G1X372.97Y202.80
G1X375.39Y203.66
G1X375.53Y203.86
G1X375.44Y204.15
G1X375.80Y204.28
G1X375.89Y204.01
M05

; pass:2/2
;_gc_nextgen_svg_id:pathSlctbcdvnd1,node:path,mb:color:#000000,mb:id:pathSlctbcdvnd1,mb:clone_of:path613_6_,clip_working_area_clipped:false
G0X375.89Y204.01
F200;#000000
; gcode_before_path_color
M3S0
G4P0
M03 S1300 ; color: #000000

G1X375.90Y203.55
G1X375.65Y203.29
G1X373.12Y202.38
G1X372.97Y202.80
G1X375.39Y203.66
G1X375.53Y203.86
G1X375.44Y204.15
G1X375.80Y204.28
G1X375.89Y204.01
M05

; end of job
M05
M100P0 ; mrbeam_compressor off
