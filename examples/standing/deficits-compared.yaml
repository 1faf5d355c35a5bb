# A study (docs/reports.md): the person of deficits.yaml on its 0.02 rad toes-up tilt, healthy
# and under each of the four deficits, in one command. `sepdyn run` runs the five variants into
# out/deficits-compared/<variant>/ and overlays them in out/deficits-compared/overlay.html, with
# each run's time to lose a foot contact (docs/senses.md gives what the statics predict).
study: deficits-compared
description: "The four sensory deficits against a healthy stance on one platform tilt"
scenarios:
  - {label: person, file: deficits.yaml}
variants:
  - {label: healthy}
  - {label: vestibular-loss, set: [controller.deficit=vestibular-loss]}
  - {label: eyes-closed, set: [controller.deficit=eyes-closed]}
  - {label: neuropathy, set: [controller.deficit=neuropathy]}
  - {label: slowed-reflexes, set: [controller.deficit=slowed-reflexes]}
