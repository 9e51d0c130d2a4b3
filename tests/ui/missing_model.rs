mod kernel {
    flexlink_macros::model!("model/no_such_model.flex");
}

fn main() {
    // The stubs keep this from adding a second error.
    let _ = kernel::N;
}
