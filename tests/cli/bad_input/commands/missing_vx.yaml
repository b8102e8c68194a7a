commands:
  - {t: 0}
