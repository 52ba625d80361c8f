# The never-stall variant (pilot A, chosen over B and C: docs/results.md): a fixed 60 s window cut in 3 parts,
# fitness = 3 x the worst part's eq. 6, so a gait must keep its pace for the whole minute.
fitness: {seconds: 60.0, windows: 3}
