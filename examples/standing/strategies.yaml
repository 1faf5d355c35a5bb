# A study (docs/reports.md): the three balance strategies of docs/human.md on one platform
# translation (2 cm backwards in half a second) and one rotation (0.01 rad toes-up in half a
# second), six runs on one page. `sepdyn run` writes out/strategies/<strategy>-<motion>/ and the
# overlay out/strategies/overlay.html, whose table gives each run's ankle and hip shares and
# its time to lose a foot contact. The hip strategy's ankle is passive: it rides the translation
# but cannot resist the rotation, and its toe lifts at about 1.0 s.
study: strategies
description: "Ankle, hip and mixed strategies on a platform translation and a platform rotation"
scenarios:
  - {label: ankle, file: strategy-ankle.yaml}
  - {label: hip, file: strategy-hip.yaml}
  - {label: mixed, file: strategy-mixed.yaml}
variants:
  - {label: translation}
  - label: rotation
    set: [base.x.profile.to=0, base.tilt.mode=prescribed, base.tilt.profile.type=smooth_ramp,
          base.tilt.profile.from=0, base.tilt.profile.to=0.01, base.tilt.profile.start=0.5,
          base.tilt.profile.duration=0.5]
