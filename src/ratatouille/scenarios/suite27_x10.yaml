# The scenarios of suite27 with 10 seeds each from the 'reseed' range,
# seeds 40000000000..40000000269, used nowhere else (docs/simulator.md, 'Seed ranges').
# Written by the scene generator; do not edit by hand. Made with:
#   ratatouille scenes --reseed suite27 --per-scenario 10 --out src/ratatouille/scenarios/suite27_x10.yaml
# Schema: docs/simulator.md.
name: suite27_x10
scenarios:
  - name: straight_s1_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [40000000000, 40000000001, 40000000002, 40000000003, 40000000004, 40000000005, 40000000006, 40000000007, 40000000008, 40000000009]
  - name: straight_s1_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [40000000010, 40000000011, 40000000012, 40000000013, 40000000014, 40000000015, 40000000016, 40000000017, 40000000018, 40000000019]
  - name: straight_s1_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [40000000020, 40000000021, 40000000022, 40000000023, 40000000024, 40000000025, 40000000026, 40000000027, 40000000028, 40000000029]
  - name: straight_s2_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [40000000030, 40000000031, 40000000032, 40000000033, 40000000034, 40000000035, 40000000036, 40000000037, 40000000038, 40000000039]
  - name: straight_s2_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [40000000040, 40000000041, 40000000042, 40000000043, 40000000044, 40000000045, 40000000046, 40000000047, 40000000048, 40000000049]
  - name: straight_s2_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [40000000050, 40000000051, 40000000052, 40000000053, 40000000054, 40000000055, 40000000056, 40000000057, 40000000058, 40000000059]
  - name: straight_s3_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [40000000060, 40000000061, 40000000062, 40000000063, 40000000064, 40000000065, 40000000066, 40000000067, 40000000068, 40000000069]
  - name: straight_s3_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [40000000070, 40000000071, 40000000072, 40000000073, 40000000074, 40000000075, 40000000076, 40000000077, 40000000078, 40000000079]
  - name: straight_s3_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [40000000080, 40000000081, 40000000082, 40000000083, 40000000084, 40000000085, 40000000086, 40000000087, 40000000088, 40000000089]
  - name: circle_cw_s1_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [40000000090, 40000000091, 40000000092, 40000000093, 40000000094, 40000000095, 40000000096, 40000000097, 40000000098, 40000000099]
  - name: circle_cw_s1_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [40000000100, 40000000101, 40000000102, 40000000103, 40000000104, 40000000105, 40000000106, 40000000107, 40000000108, 40000000109]
  - name: circle_cw_s1_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [40000000110, 40000000111, 40000000112, 40000000113, 40000000114, 40000000115, 40000000116, 40000000117, 40000000118, 40000000119]
  - name: circle_cw_s2_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [40000000120, 40000000121, 40000000122, 40000000123, 40000000124, 40000000125, 40000000126, 40000000127, 40000000128, 40000000129]
  - name: circle_cw_s2_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [40000000130, 40000000131, 40000000132, 40000000133, 40000000134, 40000000135, 40000000136, 40000000137, 40000000138, 40000000139]
  - name: circle_cw_s2_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [40000000140, 40000000141, 40000000142, 40000000143, 40000000144, 40000000145, 40000000146, 40000000147, 40000000148, 40000000149]
  - name: circle_cw_s3_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [40000000150, 40000000151, 40000000152, 40000000153, 40000000154, 40000000155, 40000000156, 40000000157, 40000000158, 40000000159]
  - name: circle_cw_s3_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [40000000160, 40000000161, 40000000162, 40000000163, 40000000164, 40000000165, 40000000166, 40000000167, 40000000168, 40000000169]
  - name: circle_cw_s3_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [40000000170, 40000000171, 40000000172, 40000000173, 40000000174, 40000000175, 40000000176, 40000000177, 40000000178, 40000000179]
  - name: circle_ccw_s1_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [40000000180, 40000000181, 40000000182, 40000000183, 40000000184, 40000000185, 40000000186, 40000000187, 40000000188, 40000000189]
  - name: circle_ccw_s1_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [40000000190, 40000000191, 40000000192, 40000000193, 40000000194, 40000000195, 40000000196, 40000000197, 40000000198, 40000000199]
  - name: circle_ccw_s1_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [40000000200, 40000000201, 40000000202, 40000000203, 40000000204, 40000000205, 40000000206, 40000000207, 40000000208, 40000000209]
  - name: circle_ccw_s2_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [40000000210, 40000000211, 40000000212, 40000000213, 40000000214, 40000000215, 40000000216, 40000000217, 40000000218, 40000000219]
  - name: circle_ccw_s2_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [40000000220, 40000000221, 40000000222, 40000000223, 40000000224, 40000000225, 40000000226, 40000000227, 40000000228, 40000000229]
  - name: circle_ccw_s2_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [40000000230, 40000000231, 40000000232, 40000000233, 40000000234, 40000000235, 40000000236, 40000000237, 40000000238, 40000000239]
  - name: circle_ccw_s3_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [40000000240, 40000000241, 40000000242, 40000000243, 40000000244, 40000000245, 40000000246, 40000000247, 40000000248, 40000000249]
  - name: circle_ccw_s3_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [40000000250, 40000000251, 40000000252, 40000000253, 40000000254, 40000000255, 40000000256, 40000000257, 40000000258, 40000000259]
  - name: circle_ccw_s3_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [40000000260, 40000000261, 40000000262, 40000000263, 40000000264, 40000000265, 40000000266, 40000000267, 40000000268, 40000000269]
