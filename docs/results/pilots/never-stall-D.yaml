# Pilot D: A (a fixed 60 s window cut in 3 parts) with joint-position feedback: a stretch
# reflex without a washout (f_i = theta_i, k = +1), so a joint that drifts is pulled back
fitness: {seconds: 60.0, windows: 3}
cpg: {feedback: joint_position, feedback_gain: 1.0}
