behaviors:
  - Crawler
