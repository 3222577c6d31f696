"""Depth-completion networks with a depth head and an uncertainty (log sigma^2) head.

S2D (Ma & Karaman 2018), U-S2D (Ma et al. 2019) and FastDepth* (Wofk et al. 2019, with a depth
input branch) as in Tao et al. 2022. Every network takes raw arrays (grey 0..255, sparse depth in
metres, 0 = no return), normalises inside, pads to its stride and crops back, so any image size
works. Depth is predicted in log space as a residual over the lidar ring prior (prefill.py):
depth = prior * exp(logit), or depth_scale * exp(logit) in columns without any return. The depth
head starts at zero, so an untrained network reproduces the prior and training learns the
image-guided corrections (edges, sky at 256 m, surfaces between rings). The uncertainty head
predicts log sigma^2, which keeps L_unc stable.

Parameters of the uncertainty decoder live under the attribute `unc_decoder`, so training stages
can freeze "everything else" by name.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .prefill import lidar_prior

ARCHS = ("fastdepth", "s2d", "us2d")
UNCERTAINTY_MODULE = "unc_decoder"
# Clamps keep exp() finite: depth in [3.4 mm, 4 km] for depth_scale 10, sigma in [0.9 mm, 400 m].
LOG_DEPTH_RANGE = (-8.0, 6.0)
LOG_VAR_RANGE = (-14.0, 12.0)


def conv_bn(cin, cout, kernel, stride=1, groups=1, relu=True, upsample=False) -> nn.Sequential:
    """Convolution + BatchNorm (+ ReLU) as one Sequential, so inference can fold the BN away.

    With `upsample`, the layer doubles the size as Laina et al. and Ma et al. do: zero-unpooling (each
    input at the top-left of its 2 x 2 block) followed by a k x k convolution, which is a stride-2
    transposed convolution. It touches only the taps that meet an input, 9 per four outputs at k = 3
    and 25 at k = 5 (a low-resolution 3 x 3 convolution with four outputs per channel and a pixel
    shuffle, which this replaced, took 36): U-S2D's decoders need a quarter of the multiply-adds.
    """
    pad = kernel // 2
    if upsample:
        layers = [nn.ConvTranspose2d(cin, cout, kernel, 2, pad, output_padding=1, bias=False), nn.BatchNorm2d(cout)]
    else:
        layers = [nn.Conv2d(cin, cout, kernel, stride, pad, groups=groups, bias=False), nn.BatchNorm2d(cout)]
    if relu:
        layers.append(nn.ReLU(inplace=True))
    return nn.Sequential(*layers)


class CompletionNet(nn.Module):
    """Shared input normalisation, padding to the stride and output parameterisation."""

    arch: str
    stride = 32

    def __init__(self, depth_scale: float = 10.0):
        super().__init__()
        if depth_scale <= 0:
            raise ValueError(f"depth_scale must be positive, got {depth_scale}")
        self.depth_scale = float(depth_scale)

    @property
    def config(self) -> dict:
        """Constructor arguments, saved in checkpoints to rebuild the same network."""
        return {"depth_scale": self.depth_scale}

    def logits(self, image: torch.Tensor, depth: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Depth and log-variance logits from normalised, stride-padded inputs (B x 1 x H x W)."""
        raise NotImplementedError

    def forward(self, image: torch.Tensor, sparse: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(depth in metres, log sigma^2) for a grey image (0..255) and sparse depth (m), B x 1 x H x W."""
        return self.finish(*self.logits(*self.prepare(image, sparse)), sparse)

    def prepare(self, image: torch.Tensor, sparse: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The logits' inputs: normalised and padded to the stride (a deployment runtime runs `logits`
        on them; this stays in torch, and inference finishes in numba, see inference._finish)."""
        if image.dim() != 4 or image.shape[1] != 1 or sparse.shape != image.shape:
            raise ValueError(
                f"expected image and sparse of shape B x 1 x H x W, got {tuple(image.shape)} and {tuple(sparse.shape)}"
            )
        h, w = image.shape[-2:]
        pad_h, pad_w = -h % self.stride, -w % self.stride
        image = F.pad(image.float() / 255.0, (0, pad_w, 0, pad_h), mode="replicate")
        depth = F.pad(sparse.float() / self.depth_scale, (0, pad_w, 0, pad_h))
        return image, depth

    def finish(self, depth_logit: torch.Tensor, log_var: torch.Tensor, sparse: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Depth (m) and log sigma^2 at the input size: the logits relative to the lidar ring prior."""
        depth_logit, log_var = self.input_size_logits(depth_logit, log_var, *sparse.shape[-2:])
        prior = lidar_prior(sparse.float())
        base = torch.where(prior > 0, torch.log(prior.clamp(min=1e-3) / self.depth_scale), torch.zeros_like(prior))
        depth_out = self.depth_scale * torch.exp((depth_logit + base).clamp(*LOG_DEPTH_RANGE))
        return depth_out, log_var.clamp(*LOG_VAR_RANGE)

    def input_size_logits(self, depth_logit: torch.Tensor, log_var: torch.Tensor, h: int, w: int):
        """The logits upsampled to the padded size if the network ends below it, cropped to h x w, in
        float32 (undoing a lower-precision autocast: the prior, exp() and the outputs stay float32)."""
        depth_logit, log_var = depth_logit.float(), log_var.float()
        size = (h + -h % self.stride, w + -w % self.stride)
        if depth_logit.shape[-2:] != size:
            depth_logit = F.interpolate(depth_logit, size=size, mode="bilinear", align_corners=False)
            log_var = F.interpolate(log_var, size=size, mode="bilinear", align_corners=False)
        return depth_logit[..., :h, :w], log_var[..., :h, :w]


# ---------------------------------------------------------------- ResNet-18 encoder (S2D, U-S2D)

class BasicBlock(nn.Module):
    def __init__(self, cin, cout, stride):
        super().__init__()
        self.body = nn.Sequential(conv_bn(cin, cout, 3, stride), conv_bn(cout, cout, 3, relu=False))
        self.shortcut = conv_bn(cin, cout, 1, stride, relu=False) if stride != 1 or cin != cout else nn.Identity()

    def forward(self, x):
        return F.relu(self.body(x) + self.shortcut(x), inplace=True)


class ResNetEncoder(nn.Module):
    """ResNet-18 on the stacked [grey, depth] input; returns features at strides 2, 4, 8, 16, 32."""

    widths = (64, 64, 128, 256, 512)

    def __init__(self, in_channels=2):
        super().__init__()
        self.stem = conv_bn(in_channels, 64, 7, 2)
        stages, cin = [], 64
        for i, cout in enumerate(self.widths[1:]):
            stride = 1 if i == 0 else 2
            stages.append(nn.Sequential(BasicBlock(cin, cout, stride), BasicBlock(cout, cout, 1)))
            cin = cout
        self.stages = nn.ModuleList(stages)

    def forward(self, x) -> list[torch.Tensor]:
        x = self.stem(x)
        features = [x]
        x = F.max_pool2d(x, 3, 2, 1)
        for stage in self.stages:
            x = stage(x)
            features.append(x)
        return features


class UpProjection(nn.Module):
    """Laina et al. up-projection: unpool + 5x5 conv (+3x3 conv) with a 5x5 projection shortcut."""

    def __init__(self, cin, cout):
        super().__init__()
        self.upper = nn.Sequential(conv_bn(cin, cout, 5, upsample=True), conv_bn(cout, cout, 3, relu=False))
        self.lower = conv_bn(cin, cout, 5, upsample=True, relu=False)

    def forward(self, x):
        return F.relu(self.upper(x) + self.lower(x), inplace=True)


class UpProjectionDecoder(nn.Module):
    """S2D decoder: 1x1 conv to half the channels, four up-projections, 3x3 conv (output at stride 2)."""

    def __init__(self, cin=512):
        super().__init__()
        c = cin // 2
        self.reduce = conv_bn(cin, c, 1)
        self.ups = nn.Sequential(*[UpProjection(c >> i, c >> (i + 1)) for i in range(4)])
        self.head = nn.Conv2d(c >> 4, 1, 3, padding=1)

    def forward(self, features):
        return self.head(self.ups(self.reduce(features[-1])))


class ResNetCompletionNet(CompletionNet):
    """ResNet encoder on image + sparse depth, with the uncertainty decoder an identical copy of the
    depth decoder (S2D and U-S2D differ only in `decoder`)."""

    decoder: type

    def __init__(self, depth_scale: float = 10.0):
        super().__init__(depth_scale)
        self.encoder = ResNetEncoder()
        self.depth_decoder = self.decoder()
        self.unc_decoder = self.decoder()

    def logits(self, image, depth):
        features = self.encoder(torch.cat([image, depth], dim=1))
        return self.depth_decoder(features), self.unc_decoder(features)


class S2D(ResNetCompletionNet):
    arch = "s2d"
    decoder = UpProjectionDecoder


class SkipDecoder(nn.Module):
    """U-S2D decoder: 2x up-convolutions, each output concatenated with the encoder feature
    of the same resolution (long skips), up to full resolution and a 1x1 head."""

    def __init__(self, encoder_widths=ResNetEncoder.widths, widths=(256, 128, 64, 64, 32)):
        super().__init__()
        skips = encoder_widths[-2::-1] + (0,)
        ups, cin = [], encoder_widths[-1]
        for cout, skip in zip(widths, skips):
            ups.append(conv_bn(cin, cout, 3, upsample=True))
            cin = cout + skip
        self.ups = nn.ModuleList(ups)
        self.head = nn.Conv2d(cin, 1, 1)

    def forward(self, features):
        x = features[-1]
        skips = features[-2::-1]
        for i, up in enumerate(self.ups):
            x = up(x)
            if i < len(skips):
                x = torch.cat([x, skips[i]], dim=1)
        return self.head(x)


class US2D(ResNetCompletionNet):
    arch = "us2d"
    decoder = SkipDecoder


# ---------------------------------------------------------------- FastDepth*

def depthwise_separable(cin, cout, kernel, stride=1) -> nn.Sequential:
    return nn.Sequential(conv_bn(cin, cin, kernel, stride, groups=cin), conv_bn(cin, cout, 1))


class NNConv5Decoder(nn.Module):
    """FastDepth decoder layers: 5x5 depthwise-separable conv, then nearest 2x upsampling, with
    additive skips from the encoder where `skips` names one (by encoder-feature index).

    The last upsampling is left to the caller, after the 1x1 head: upsampling one channel instead
    of 32 at full resolution saves about a third of FastDepth*'s CPU time.
    """

    def __init__(self, widths, skips: dict[int, int]):
        super().__init__()
        self.layers = nn.ModuleList(depthwise_separable(a, b, 5) for a, b in zip(widths[:-1], widths[1:]))
        self.skips = skips
        self.head = nn.Conv2d(widths[-1], 1, 1)

    def forward(self, x, features, keep: int | None = None):
        """Head output at half resolution; with `keep`, also the feature after layer `keep`."""
        kept = None
        last = len(self.layers) - 1
        for i, layer in enumerate(self.layers):
            x = layer(x)
            if i < last:
                x = F.interpolate(x, scale_factor=2, mode="nearest")
            if i in self.skips:
                x = x + features[self.skips[i]]
            if i == keep:
                kept = x
        return self.head(x), kept


class FastDepthStar(CompletionNet):
    """MobileNet encoder on the grey image; one conv on the sparse depth whose feature is
    concatenated with the first image feature; NNConv5 decoder with additive skips. The
    uncertainty decoder is a copy of the last three decoder layers (two NNConv5 layers + head)
    with the last additive skip, fed by the depth decoder's stride-4 feature."""

    arch = "fastdepth"
    # (out channels, stride) of MobileNet v1's 13 depthwise-separable layers.
    MOBILENET = ((64, 1), (128, 2), (128, 1), (256, 2), (256, 1), (512, 2)) + ((512, 1),) * 5 + ((1024, 2), (1024, 1))
    DEPTH_CHANNELS = 16  # output of the single depth-input convolution

    def __init__(self, depth_scale: float = 10.0, width: float = 1.0):
        """`width` multiplies every layer's channels but the depth stem's (MobileNet's alpha): at 0.5 the
        network has a quarter of the multiply-adds, for CPUs that cannot complete full width in time."""
        super().__init__(depth_scale)
        if not 0.0 < width <= 1.0:
            raise ValueError(f"width must be in (0, 1], got {width}")
        self.width = float(width)

        def channels(full: int) -> int:
            return max(8, round(full * self.width))

        self.image_stem = conv_bn(1, channels(32), 3, 2)
        self.depth_stem = conv_bn(1, self.DEPTH_CHANNELS, 3, 2)
        layers, cin = [], channels(32) + self.DEPTH_CHANNELS
        for cout, stride in self.MOBILENET:
            layers.append(depthwise_separable(cin, channels(cout), 3, stride))
            cin = channels(cout)
        self.encoder = nn.ModuleList(layers)
        widths = tuple(channels(w) for w in (1024, 512, 256, 128, 64, 32))
        # Decoder layer i (0-based) output gets encoder layer j's feature added: strides 8, 4, 2.
        self.depth_decoder = NNConv5Decoder(widths, {1: 4, 2: 2, 3: 0})
        self.unc_decoder = NNConv5Decoder(widths[3:], {0: 0})

    def logits(self, image, depth):
        x = torch.cat([self.image_stem(image), self.depth_stem(depth)], dim=1)
        features = []
        for layer in self.encoder:
            x = layer(x)
            features.append(x)
        depth_logit, stride4 = self.depth_decoder(x, features, keep=2)
        log_var, _ = self.unc_decoder(stride4, features)
        return depth_logit, log_var

    @property
    def config(self) -> dict:
        """The width only where it is not the full one, so full-width checkpoints keep their digest (and
        their int8 twins and cached exports stay valid)."""
        return {**super().config, **({} if self.width == 1.0 else {"width": self.width})}


NETWORKS = {cls.arch: cls for cls in (FastDepthStar, S2D, US2D)}


def build_network(arch: str, **config) -> CompletionNet:
    """A fresh network by architecture name and its config: random weights, a zero depth head."""
    if arch not in NETWORKS:
        raise ValueError(f"unknown architecture {arch!r}; choose one of {', '.join(ARCHS)}")
    net = NETWORKS[arch](**config)
    nn.init.zeros_(net.depth_decoder.head.weight)
    nn.init.zeros_(net.depth_decoder.head.bias)
    return net
