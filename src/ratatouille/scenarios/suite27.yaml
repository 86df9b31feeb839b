# The paper's 27-scenario evaluation suite (108 episodes).
# 3 paths x {1,2,3} static humans on the path x {0,3,6} dynamic humans (2:1 regular:aggressive),
# 4 seeded episodes each. Schema: docs/simulator.md.
name: suite27
scenarios:
  - name: straight_s1_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [1000, 1001, 1002, 1003]
  - name: straight_s1_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [1100, 1101, 1102, 1103]
  - name: straight_s1_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [1200, 1201, 1202, 1203]
  - name: straight_s2_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [1300, 1301, 1302, 1303]
  - name: straight_s2_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [1400, 1401, 1402, 1403]
  - name: straight_s2_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [1500, 1501, 1502, 1503]
  - name: straight_s3_d0
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [1600, 1601, 1602, 1603]
  - name: straight_s3_d3
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [1700, 1701, 1702, 1703]
  - name: straight_s3_d6
    group: straight
    path: {type: straight, length: 8.0}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [1800, 1801, 1802, 1803]
  - name: circle_cw_s1_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [1900, 1901, 1902, 1903]
  - name: circle_cw_s1_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [2000, 2001, 2002, 2003]
  - name: circle_cw_s1_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [2100, 2101, 2102, 2103]
  - name: circle_cw_s2_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [2200, 2201, 2202, 2203]
  - name: circle_cw_s2_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [2300, 2301, 2302, 2303]
  - name: circle_cw_s2_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [2400, 2401, 2402, 2403]
  - name: circle_cw_s3_d0
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [2500, 2501, 2502, 2503]
  - name: circle_cw_s3_d3
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [2600, 2601, 2602, 2603]
  - name: circle_cw_s3_d6
    group: circle_cw
    path: {type: circle, diameter: 8.0, clockwise: true}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [2700, 2701, 2702, 2703]
  - name: circle_ccw_s1_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [2800, 2801, 2802, 2803]
  - name: circle_ccw_s1_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 2
    aggressive: 1
    seeds: [2900, 2901, 2902, 2903]
  - name: circle_ccw_s1_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 1
    regular: 4
    aggressive: 2
    seeds: [3000, 3001, 3002, 3003]
  - name: circle_ccw_s2_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [3100, 3101, 3102, 3103]
  - name: circle_ccw_s2_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 2
    aggressive: 1
    seeds: [3200, 3201, 3202, 3203]
  - name: circle_ccw_s2_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 2
    regular: 4
    aggressive: 2
    seeds: [3300, 3301, 3302, 3303]
  - name: circle_ccw_s3_d0
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [3400, 3401, 3402, 3403]
  - name: circle_ccw_s3_d3
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 2
    aggressive: 1
    seeds: [3500, 3501, 3502, 3503]
  - name: circle_ccw_s3_d6
    group: circle_ccw
    path: {type: circle, diameter: 8.0, clockwise: false}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [3600, 3601, 3602, 3603]
