//! Fuzz target: see `bumpsim::fuzzing::check_profile_csv` for what must hold.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bumpsim::fuzzing::check_profile_csv(data));
