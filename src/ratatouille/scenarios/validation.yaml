# Validation suite for checkpoint selection: the same 27 scenarios, different seeds (54 episodes).
# 3 paths x {1,2,3} static humans on the path x {0,3,6} dynamic humans (2:1 regular:aggressive),
# 2 seeded episodes each. Schema: docs/simulator.md.
name: validation
scenarios:
  - name: straight_s1_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [70000, 70001]
  - name: straight_s1_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [70100, 70101]
  - name: straight_s1_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [70200, 70201]
  - name: straight_s2_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [70300, 70301]
  - name: straight_s2_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [70400, 70401]
  - name: straight_s2_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [70500, 70501]
  - name: straight_s3_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [70600, 70601]
  - name: straight_s3_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [70700, 70701]
  - name: straight_s3_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [70800, 70801]
  - name: circle_cw_s1_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [70900, 70901]
  - name: circle_cw_s1_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [71000, 71001]
  - name: circle_cw_s1_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [71100, 71101]
  - name: circle_cw_s2_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [71200, 71201]
  - name: circle_cw_s2_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [71300, 71301]
  - name: circle_cw_s2_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [71400, 71401]
  - name: circle_cw_s3_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [71500, 71501]
  - name: circle_cw_s3_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [71600, 71601]
  - name: circle_cw_s3_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [71700, 71701]
  - name: circle_ccw_s1_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [71800, 71801]
  - name: circle_ccw_s1_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [71900, 71901]
  - name: circle_ccw_s1_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [72000, 72001]
  - name: circle_ccw_s2_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [72100, 72101]
  - name: circle_ccw_s2_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [72200, 72201]
  - name: circle_ccw_s2_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [72300, 72301]
  - name: circle_ccw_s3_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [72400, 72401]
  - name: circle_ccw_s3_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [72500, 72501]
  - name: circle_ccw_s3_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [72600, 72601]
