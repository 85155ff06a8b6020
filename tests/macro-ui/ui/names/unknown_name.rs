//! A misspelt name is an error at the name, with the closest declared name suggested;
//! code using the model's struct reports nothing more (the macro emits a stub of it).

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord height: m;
        body b in ground { mass: m, at: [0, 0, height] }
        spring s { k: k, stretch: heigth }
    }
}

fn main() {
    let model = M::default();
    let _params: MParams = model.params;
}
