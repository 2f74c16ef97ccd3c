"""Python processors the tests use in this process and hand to the CLI with
--python (the same file, so both register the same types)."""
import numpy as np

import voxflow


@voxflow.register
class TestPattern(voxflow.Processor):
    """A known image: red rising to the right, green downwards, alpha 1,
    depth rising to the right."""
    outports = [voxflow.Outport("image", "Image")]
    properties = [voxflow.IntProperty("width", "Width", 8, 1, 256), voxflow.IntProperty("height", "Height", 6, 1, 256)]

    def process(self):
        w, h = self.width, self.height
        rgba = np.zeros((h, w, 4), np.float32)
        rgba[..., 0] = np.linspace(0.0, 1.0, w)[None, :]
        rgba[..., 1] = np.linspace(0.0, 1.0, h)[:, None]
        rgba[..., 3] = 1.0
        depth = np.repeat(np.linspace(0.0, 0.9, w, dtype=np.float32)[None, :], h, axis=0)
        return voxflow.Image(rgba, depth)


@voxflow.register
class TestGain(voxflow.Processor):
    """Scales the colour of an image (or fails on purpose, for the tests)."""
    inports = [voxflow.Inport("image", "Image")]
    outports = [voxflow.Outport("image", "Image")]
    properties = [
        voxflow.FloatProperty("gain", "Gain", 0.5, 0.0, 1.0),
        voxflow.OptionProperty("fail", "Fail", ["no", "raise", "shape", "nothing", "type"], "no"),
    ]

    def process(self):
        img = self.input("image")
        if self.fail == "raise":
            raise ValueError("boom")
        if self.fail == "shape":
            return np.zeros((3, 5, 7), np.float32)
        if self.fail == "nothing":
            return None
        if self.fail == "type":
            return "not an image"
        rgba = img.color_float.copy()
        rgba[..., :3] *= self.gain
        return {"image": voxflow.Image(rgba, img.depth)}
