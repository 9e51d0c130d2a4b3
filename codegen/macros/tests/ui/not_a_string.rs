mod kernel {
    flexlink_macros::model!(model / beam_particle);
}

fn main() {}
