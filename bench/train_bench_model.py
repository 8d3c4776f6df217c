"""train_bench.py's model and losses in PyTorch, mirroring src/ssosil_learning/model/src."""

import math

import torch
import torch.nn as nn
import torch.nn.functional as F


# ------------------------------------------------------------ model (mirrors model/src)

def zero_init(module):
    nn.init.zeros_(module.weight)
    nn.init.zeros_(module.bias)


def he_init(module):
    nn.init.kaiming_normal_(module.weight, a=0.0, mode="fan_in", nonlinearity="relu")
    nn.init.zeros_(module.bias)


class FrameEncoder(nn.Module):
    NUM_FILM_LAYERS = 3

    def __init__(self, in_channels, image_size, channels, strides, feature_dim, film_dim,
                 input_scale=1.0, film_zero_init=False):
        super().__init__()
        self.input_scale = input_scale
        self.first_film = len(channels) - self.NUM_FILM_LAYERS
        self.has_film = film_dim > 0
        cin = in_channels
        side = image_size
        # Registered in the C++ order: conv_i, film_i per layer, then fc.
        for i, (cout, stride) in enumerate(zip(channels, strides)):
            self.add_module(f"conv{i}", nn.Conv2d(cin, cout, 3, stride=stride, padding=1))
            if film_dim > 0 and i >= self.first_film:
                self.add_module(f"film{i}", nn.Linear(film_dim, 2 * cout))
            side = (side + 2 - 3) // stride + 1
            cin = cout
        self.num_layers = len(channels)
        self.fc = nn.Linear(cin * side * side, feature_dim)
        with torch.no_grad():
            for i in range(self.num_layers):
                he_init(getattr(self, f"conv{i}"))
            he_init(self.fc)
            if film_zero_init and film_dim > 0:
                for i in range(self.first_film, self.num_layers):
                    zero_init(getattr(self, f"film{i}"))
            for i in range(self.num_layers):  # channels-last weights, as the C++ encoder
                conv = getattr(self, f"conv{i}")
                conv.weight.data = conv.weight.data.contiguous(memory_format=torch.channels_last)

    def forward(self, x, z=None):
        modulate = z is not None and self.has_film
        s = self.input_scale
        h = (x * s).sub_(0.5 * s) if s != 1.0 else x - 0.5
        dtype = torch.get_autocast_cpu_dtype() if torch.is_autocast_cpu_enabled() else h.dtype
        h = h.to(dtype=dtype, memory_format=torch.channels_last)  # one copy (as the C++ model)
        for i in range(self.num_layers):
            h = getattr(self, f"conv{i}")(h)
            if modulate and i >= self.first_film:
                g, b = getattr(self, f"film{i}")(z).chunk(2, 1)
                h = h * (1 + g.unsqueeze(-1).unsqueeze(-1)) + b.unsqueeze(-1).unsqueeze(-1)
            h = torch.relu(h)
        return torch.relu(self.fc(h.flatten(1)))


class EncoderLayer(nn.TransformerEncoderLayer):
    """libtorch 1.13's TransformerEncoderLayer calls its attention with need_weights=true
    (head-averaged weights computed and dropped); Python's layer passes False. Same here."""

    def _sa_block(self, x, attn_mask, key_padding_mask):
        x = self.self_attn(x, x, x, attn_mask=attn_mask, key_padding_mask=key_padding_mask,
                           need_weights=True)[0]
        return self.dropout1(x)


def sinusoidal_positions(length, d):
    pos = torch.arange(length, dtype=torch.float).unsqueeze(1)
    i = torch.arange(d, dtype=torch.float).unsqueeze(0)
    angle = pos * torch.exp(-math.log(10000.0) * (2 * torch.floor(i / 2)) / d)
    even = (torch.arange(d) % 2 == 0).unsqueeze(0)
    return torch.where(even, torch.sin(angle), torch.cos(angle))


class DemoEncoder(nn.Module):
    def __init__(self, m, feature_dim):
        super().__init__()
        self.kind = m["demo_encoder"]
        self.embedding_dim = m["embedding_dim"]
        self.d_model = m["d_model"]
        if self.kind == "final_frame":
            self.final_head = nn.Linear(feature_dim, self.embedding_dim)
            self.num_segments = 1
            return
        self.num_segments = 2 if self.kind == "compositional" else 1
        d = self.d_model
        self.in_proj = nn.Linear(feature_dim, d)
        self.cls = nn.Parameter(torch.randn(self.num_segments, d) * 0.02)
        layer = EncoderLayer(d, m["transformer_heads"], dim_feedforward=2 * d, dropout=0.0)
        self.transformer = nn.TransformerEncoder(layer, m["transformer_layers"],
                                                 enable_nested_tensor=False)
        self.norm = nn.LayerNorm(d)
        for s in range(self.num_segments):
            self.add_module(f"head{s}", nn.Linear(d, self.embedding_dim // self.num_segments))

    def encode_sequence(self, features, lengths, segment):
        batch = len(lengths)
        x = self.in_proj(features)
        pieces = torch.split(x, lengths, 0)
        padded = nn.utils.rnn.pad_sequence(pieces, batch_first=False)  # [T, B, d]
        t_max = padded.size(0)
        padded = padded + sinusoidal_positions(t_max, self.d_model).unsqueeze(1)
        cls = self.cls[segment].view(1, 1, self.d_model).expand(1, batch, self.d_model)
        seq = torch.cat([cls, padded], 0)
        lens = torch.tensor(lengths, dtype=torch.long)
        pad_mask = torch.arange(t_max + 1).unsqueeze(0) > lens.unsqueeze(1)
        out = self.transformer(seq, src_key_padding_mask=pad_mask)
        return getattr(self, f"head{segment}")(self.norm(out[0]))

    def forward(self, segments):  # [(features, lengths)] per segment
        if self.kind == "final_frame":
            features, lengths = segments[0]
            last, offset = [], 0
            for n in lengths:
                offset += n
                last.append(offset - 1)
            idx = torch.tensor(last, dtype=torch.long)
            return F.normalize(self.final_head(features.index_select(0, idx)).float(), dim=1)
        if self.num_segments == 1:
            return F.normalize(self.encode_sequence(*segments[0], 0).float(), dim=1)
        parts = [F.normalize(self.encode_sequence(f, l, s).float(), dim=1)
                 for s, (f, l) in enumerate(segments)]
        return torch.cat(parts, 1) / math.sqrt(self.num_segments)


class FilmPolicy(nn.Module):
    def __init__(self, feature_dim, z_dim, hidden, blocks, out_dim, discrete,
                 film_zero_init=False):
        super().__init__()
        self.discrete = discrete
        self.blocks = blocks
        self.input = nn.Linear(feature_dim, hidden)
        for b in range(blocks):
            self.add_module(f"block{b}", nn.Linear(hidden, hidden))
            self.add_module(f"film{b}", nn.Linear(z_dim, 2 * hidden))
        self.head = nn.Linear(hidden, out_dim)
        if film_zero_init:
            with torch.no_grad():
                for b in range(blocks):
                    zero_init(getattr(self, f"film{b}"))

    def forward(self, features, z):
        h = F.gelu(self.input(features))
        for b in range(self.blocks):
            g, beta = getattr(self, f"film{b}")(z).chunk(2, 1)
            h = h + F.gelu(getattr(self, f"block{b}")(h) * (1 + g) + beta)
        out = self.head(h)
        return out if self.discrete else torch.tanh(out)


class OneShotModel(nn.Module):
    def __init__(self, m, image_size, out_dim, discrete):
        super().__init__()
        self.m = m
        self.frame_encoder = FrameEncoder(
            3 * m["frame_stack"], image_size, m["conv_channels"], m["conv_strides"],
            m["feature_dim"], m["embedding_dim"] if m["conv_film"] else 0, m["input_scale"],
            m["film_zero_init"])
        # The demo encoder's own CNN unless shared (model.shared_frame_encoder), never modulated.
        self.demo_frame_encoder = None if m["shared_frame_encoder"] else FrameEncoder(
            3 * m["frame_stack"], image_size, m["conv_channels"], m["conv_strides"],
            m["feature_dim"], 0, m["input_scale"], m["film_zero_init"])
        self.demo_encoder = DemoEncoder(m, m["feature_dim"])
        self.policy = FilmPolicy(m["feature_dim"], m["embedding_dim"], m["hidden"],
                                 m["film_blocks"], out_dim, discrete, m["film_zero_init"])
        self.projection = nn.Linear(m["embedding_dim"], m["embedding_dim"])
        self.bf16 = False

    # Every pass returns fp32; with bf16 its layers run under CPU autocast (as the C++ model).
    def embed(self, segments):  # [(frames, lengths)]; one CNN call for all segments
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.bf16):
            sizes = [f.size(0) for f, _ in segments]
            cnn = self.demo_frame_encoder or self.frame_encoder
            feats = torch.split(cnn(torch.cat([f for f, _ in segments], 0)), sizes, 0)
            return self.demo_encoder([(feats[i], segments[i][1])
                                      for i in range(len(segments))]).float()

    def act(self, states, z):
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.bf16):
            zc = z * math.sqrt(self.m["embedding_dim"])
            features = self.frame_encoder(states, zc if self.m["conv_film"] else None)
            return self.policy(features, zc).float()

    def project(self, z):
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.bf16):
            return self.projection(z).float()


# ----------------------------------------------------------- losses (mirrors model/src)

def imitation_loss(output, target, discrete):
    if discrete:
        return F.cross_entropy(output, target.view(-1))
    return F.mse_loss(output, target.clamp(-1.0, 1.0))


def info_nce(embeddings, labels, temperature):
    n = embeddings.size(0)
    z = F.normalize(embeddings, dim=1)
    s = torch.matmul(z, z.t()) / temperature
    l = labels.view(-1)
    same = l.unsqueeze(0) == l.unsqueeze(1)
    eye = torch.eye(n, dtype=torch.bool)
    positive = same & ~eye
    negative = ~same
    neg_lse = torch.logsumexp(s.masked_fill(~negative, -1e9), 1, keepdim=True)
    terms = F.softplus(neg_lse - s) * positive
    num_pos = positive.sum(1)
    has_pos = num_pos > 0
    if not has_pos.any().item():
        return (s * 0).sum()
    per_anchor = terms.sum(1) / num_pos.clamp_min(1)
    return per_anchor.masked_select(has_pos).mean()


def self_supervised_info_nce(v1, v2, temperature):
    ids = torch.arange(v1.size(0), dtype=torch.long)
    return info_nce(torch.cat([v1, v2], 0), torch.cat([ids, ids], 0), temperature)
