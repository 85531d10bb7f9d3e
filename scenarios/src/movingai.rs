//! MovingAI `.map` and `.scen` benchmark files.
