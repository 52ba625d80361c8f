# The improved variant (beyond the paper): a 60 s fitness window, so that evolution rewards
# locomotion that keeps going. Everything else is the paper's: the CPGs get no ground-contact
# feedback (cpg.feedback: none); docs/results.md explains why.
fitness:
  seconds: 60.0
  windows: 1
