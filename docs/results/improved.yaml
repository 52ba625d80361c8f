# The improved variant (beyond the paper): ground-contact feedback into the CPGs and a
# 60 s fitness made of three 20 s windows (fitness = 3 x the worst window's eq. 6).
# Everything else is the paper's.
cpg:
  feedback: contact
  feedback_gain: 0.1
fitness:
  seconds: 60.0
  windows: 3
