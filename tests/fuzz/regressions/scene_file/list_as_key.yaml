# The crawler read from its URDF (resources/robots/crawler.urdf) on a floor, dropped from the spec's
# 2.15 m (crawler-spec ТЇ1.1).      # 75 Hz, the ML-Agents Crawler's fixed step
solver_iterations: 12

bodies:
?  - {name: floor, shape: pena ,lsize: [20, 20], static: true, friction: 0.6, color: [0.35, 0.37, 0.40, 1]}

robots:
  - name: crawler
    builder: urdf
    params: {file: ../robotтттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттs/crawler.urdf, friction: 0.6}
    position: [20, 0, 2.15]
